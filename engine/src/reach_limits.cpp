#include "tie/engine/reach_limits.hpp"

#include <cmath>
#include <limits>

#include "tie/engine/input_reporter.hpp"
#include "tie/engine/limits.hpp"
#include "tie/engine/reach_library.hpp"
#include "tie/engine/zero_order_hold.hpp"

namespace tie {

using input::numberText;  // shortest round-trip form, as the problem checks print numbers

std::int64_t gridPoints(double delta, double horizon) {
  const double intervals = std::ceil(horizon / delta - 1e-9);
  // Compared as doubles: converting a ratio beyond int64 would be undefined.
  if (!std::isfinite(intervals) || !(intervals >= 0.0) || intervals >= 9e18)
    return std::numeric_limits<std::int64_t>::max();
  return static_cast<std::int64_t>(intervals) + 1;
}

double reachRadiusBound(const LinearSystem& sys, const Eigen::VectorXd& start,
                        const AxisEllipsoid& goal, double horizon) {
  const double a = spectralNorm(sys.A);
  const double carry = std::exp(a * horizon);
  const double growth = a > 0.0 ? std::expm1(a * horizon) / a : horizon;
  const double speed = spectralNorm(sys.B) * sys.controls.radius() + sys.c.norm();
  const double bound =
      carry * (start.norm() + goal.center.norm() + goal.axes.maxCoeff()) + growth * speed;
  return std::isnan(bound) ? std::numeric_limits<double>::infinity() : bound;
}

std::string reachOptionsViolation(const ReachOptions& o, int n) {
  const std::int64_t points = gridPoints(o.delta, o.horizon);
  if (points > kMaxGridPoints)
    return "horizon " + numberText(o.horizon) + " / delta " + numberText(o.delta) +
           " makes more than " + std::to_string(kMaxGridPoints) + " grid points (the maximum)";
  if (o.directions > kMaxDirections)
    return std::to_string(o.directions) + " directions is above the maximum of " +
           std::to_string(kMaxDirections);
  if (o.substeps > kMaxSubsteps)
    return std::to_string(o.substeps) + " substeps is above the maximum of " +
           std::to_string(kMaxSubsteps);
  const std::int64_t families = o.method == ReachMethod::sphere ? 1 : 1 + o.directions;
  const std::int64_t entries = points * families * n * n;
  if (entries > kMaxLibraryEntries)
    return std::to_string(points) + " grid points x " + std::to_string(families) +
           " ellipsoids x " + std::to_string(n) + "^2 = " + std::to_string(entries) +
           " stored entries is above the maximum of " + std::to_string(kMaxLibraryEntries);
  const std::int64_t steps = o.method == ReachMethod::sphere ? 0 : points * o.substeps * families;
  if (steps > kMaxRecursionSteps)
    return std::to_string(points) + " grid points x " + std::to_string(o.substeps) +
           " substeps x " + std::to_string(families) + " ellipsoids = " + std::to_string(steps) +
           " recursion steps is above the maximum of " + std::to_string(kMaxRecursionSteps);
  return "";
}

}  // namespace tie
