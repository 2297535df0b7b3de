#pragma once
// The linear time-invariant model x' = A x + B u + c with a convex control set U, either a box
// [lower, upper] or an ellipsoid E(center, shape). Everything the reachability library and the
// planners know about the dynamics is here.
#include <Eigen/Dense>

namespace tie {

struct ControlSet {
  enum class Kind { box, ellipsoid };
  Kind kind = Kind::box;
  // box
  Eigen::VectorXd lower, upper;
  // ellipsoid E(center, shape) = {u : (u - center)^T shape^-1 (u - center) <= 1}
  Eigen::VectorXd center;
  Eigen::MatrixXd shape;

  static ControlSet makeBox(Eigen::VectorXd lower, Eigen::VectorXd upper);
  static ControlSet makeEllipsoid(Eigen::VectorXd center, Eigen::MatrixXd shape);

  int dimension() const;
  // The point p about which U is symmetric: the box centre, or the ellipsoid centre.
  Eigen::VectorXd middle() const;
  // Half-widths a_i of the box (only for a box).
  Eigen::VectorXd halfWidths() const;
  // max_{u in U} ||u - middle()||.
  double radius() const;
  bool contains(const Eigen::VectorXd& u, double slack = 1e-12) const;
};

struct LinearSystem {
  Eigen::MatrixXd A;  // n x n
  Eigen::MatrixXd B;  // n x m
  Eigen::VectorXd c;  // n
  ControlSet controls;

  int stateDimension() const { return static_cast<int>(A.rows()); }
  int controlDimension() const { return static_cast<int>(B.cols()); }
  Eigen::VectorXd derivative(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const {
    return A * x + B * u + c;
  }
  // max_{u in U} ||B (u - p)||, exact for an ellipsoid and for boxes with up to 20 inputs
  // (vertex enumeration), otherwise the sound bound sum_i a_i ||b_i||.
  double maxInputSpeed() const;
};

}  // namespace tie
