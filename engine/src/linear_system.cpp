#include "tie/engine/linear_system.hpp"

#include <cmath>

#include "tie/engine/zero_order_hold.hpp"

namespace tie {

ControlSet ControlSet::makeBox(Eigen::VectorXd lower, Eigen::VectorXd upper) {
  ControlSet set;
  set.kind = Kind::box;
  set.lower = std::move(lower);
  set.upper = std::move(upper);
  return set;
}

ControlSet ControlSet::makeEllipsoid(Eigen::VectorXd center, Eigen::MatrixXd shape) {
  ControlSet set;
  set.kind = Kind::ellipsoid;
  set.center = std::move(center);
  set.shape = std::move(shape);
  return set;
}

int ControlSet::dimension() const {
  return static_cast<int>(kind == Kind::box ? lower.size() : center.size());
}

Eigen::VectorXd ControlSet::middle() const {
  return kind == Kind::box ? Eigen::VectorXd(0.5 * (lower + upper)) : center;
}

Eigen::VectorXd ControlSet::halfWidths() const {
  return 0.5 * (upper - lower);
}

double ControlSet::radius() const {
  if (kind == Kind::box) return halfWidths().norm();
  return std::sqrt(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(shape).eigenvalues().maxCoeff());
}

bool ControlSet::contains(const Eigen::VectorXd& u, double slack) const {
  if (kind == Kind::box) {
    return ((u.array() >= lower.array() - slack) && (u.array() <= upper.array() + slack)).all();
  }
  const Eigen::VectorXd d = u - center;
  return d.dot(shape.ldlt().solve(d)) <= 1.0 + slack;
}

double LinearSystem::maxInputSpeed() const {
  if (controls.kind == ControlSet::Kind::ellipsoid) {
    const Eigen::MatrixXd G = B * controls.shape * B.transpose();
    return std::sqrt(
        std::max(0.0, Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(G).eigenvalues().maxCoeff()));
  }
  const Eigen::VectorXd a = controls.halfWidths();
  const int m = static_cast<int>(a.size());
  if (m <= 20) {
    // A convex function's maximum over a box is at a vertex.
    double best = 0.0;
    Eigen::VectorXd v(m);
    for (std::uint64_t mask = 0; mask < (std::uint64_t{1} << m); ++mask) {
      for (int i = 0; i < m; ++i) v[i] = (mask >> i & 1) ? a[i] : -a[i];
      best = std::max(best, (B * v).norm());
    }
    return best;
  }
  double bound = 0.0;
  for (int i = 0; i < m; ++i) bound += a[i] * B.col(i).norm();
  return bound;
}

}  // namespace tie
