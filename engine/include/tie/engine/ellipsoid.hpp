#pragma once
// E(q, Q) = {x : (x - q)^T Q^-1 (x - q) <= 1}, stored with what membership and sampling need:
// the Cholesky factor L (Q = L L^T, for x = q + L z), its inverse (membership is
// ||L^-1 (x - q)||^2 <= 1), log det Q (volume comparison) and a bounding radius
// (>= sqrt(lambda_max(Q)), so the ball of that radius contains the ellipsoid) for prefilters.
#include <Eigen/Dense>
#include <string>

namespace tie {

// Relative slack of every membership test: points within ~1e-9 of the boundary count as inside,
// which is the sound side for an over-approximation.
inline constexpr double kMembershipSlack = 1e-9;

class Ellipsoid {
 public:
  Ellipsoid() = default;
  // Factorises `shape`; throws EngineError naming `what` if it is not positive definite or not
  // finite.
  Ellipsoid(Eigen::VectorXd center, const Eigen::MatrixXd& shape,
            const std::string& what = "ellipsoid");
  static Ellipsoid ball(const Eigen::VectorXd& center, double radius);
  // From an already computed factorisation (the library factorises at fixed size in its
  // recursion): L lower triangular with positive diagonal, inv_chol = L^-1.
  static Ellipsoid fromFactors(Eigen::VectorXd center, Eigen::MatrixXd chol,
                               Eigen::MatrixXd inv_chol, double log_det, double bounding_radius);

  int dimension() const { return static_cast<int>(center_.size()); }
  const Eigen::VectorXd& center() const { return center_; }
  Eigen::MatrixXd shape() const { return chol_ * chol_.transpose(); }
  const Eigen::MatrixXd& chol() const { return chol_; }         // lower triangular L
  const Eigen::MatrixXd& invChol() const { return inv_chol_; }  // lower triangular L^-1
  double logDet() const { return log_det_; }
  double boundingRadius() const { return bounding_radius_; }  // E ⊆ Ball(center, this)

  // (x - q)^T Q^-1 (x - q)
  double normalizedDistance2(const Eigen::VectorXd& x) const;
  bool contains(const Eigen::VectorXd& x) const {
    return normalizedDistance2(x) <= 1.0 + kMembershipSlack;
  }
  // q + L z: maps the unit ball onto the ellipsoid.
  Eigen::VectorXd fromUnitBall(const Eigen::VectorXd& z) const { return center_ + chol_ * z; }

 private:
  Eigen::VectorXd center_;
  Eigen::MatrixXd chol_;
  Eigen::MatrixXd inv_chol_;
  double log_det_ = 0.0;
  double bounding_radius_ = 0.0;
};

}  // namespace tie
