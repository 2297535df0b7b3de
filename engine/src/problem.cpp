#include "tie/engine/problem.hpp"

#include <cmath>

namespace tie {

double GoalRegion::centerDistance(const Eigen::VectorXd& x) const {
  if (indices.empty()) return (x - center).norm();
  double sum = 0.0;
  for (std::size_t i = 0; i < indices.size(); ++i) {
    const double d = x[indices[i]] - center[Eigen::Index(i)];
    sum += d * d;
  }
  return std::sqrt(sum);
}

Eigen::VectorXd GoalRegion::embed(const Eigen::VectorXd& rest, const Eigen::VectorXd& point) const {
  if (indices.empty()) return point;
  Eigen::VectorXd x = rest;
  for (std::size_t i = 0; i < indices.size(); ++i) x[indices[i]] = point[Eigen::Index(i)];
  return x;
}

AxisEllipsoid outerGoalEllipsoid(const GoalRegion& goal, const Box& state_bounds) {
  if (!goal.partial()) {
    return {goal.center, Eigen::VectorXd::Constant(goal.center.size(), goal.radius)};
  }
  const Eigen::Index n = state_bounds.lower.size();
  const double k = double(goal.indices.size());
  const Eigen::VectorXd middle = 0.5 * (state_bounds.lower + state_bounds.upper);
  // A free coordinate of zero width (lower == upper) still gets a positive axis: the ellipsoid
  // must be non-degenerate for the recursion, and a larger axis only loosens it.
  const Eigen::VectorXd half = (0.5 * (state_bounds.upper - state_bounds.lower))
                                   .cwiseMax(1e-9 * (1.0 + middle.cwiseAbs().maxCoeff()));
  AxisEllipsoid e{goal.embed(middle), half * std::sqrt(double(n))};
  for (const int i : goal.indices) e.axes[i] = goal.radius * std::sqrt(double(n) / k);
  // The corners of the ball-times-box lie on the ellipsoid's boundary: a relative 1e-9 keeps
  // them inside after rounding.
  e.axes *= 1.0 + 1e-9;
  return e;
}

bool Problem::inStateBoxObstacle(const Eigen::VectorXd& x) const {
  for (const Box& box : obstacles.state_boxes) {
    if (box.contains(x)) return true;
  }
  return false;
}

}  // namespace tie
