#pragma once
// The limits of limits.hpp applied to a reachability library, before it is built: the problem
// checks (which name the problem's fields) and ReachLibrary::build (which describes the values,
// for a library built in code) refuse the same things.
#include <Eigen/Dense>
#include <cstdint>
#include <string>

#include "tie/engine/linear_system.hpp"
#include "tie/engine/problem.hpp"

namespace tie {

struct ReachOptions;

// Grid points of a library: ceil(horizon / delta) + 1 (as ReachLibrary::build rounds it), or
// INT64_MAX when that is not a finite number in range (so that every limit refuses it).
std::int64_t gridPoints(double delta, double horizon);

// The Gronwall bound on the radius of the reachable sets over `horizon` (limits.hpp,
// kMaxReachRadius) from the start and from the goal set (outerGoalEllipsoid); +inf when it
// overflows.
double reachRadiusBound(const LinearSystem& system, const Eigen::VectorXd& start,
                        const AxisEllipsoid& goal, double horizon);

// Which limit a library with `options` for an n-dimensional system exceeds (grid points,
// directions, substeps, stored entries, recursion steps), in words naming the values; empty if
// none does.
std::string reachOptionsViolation(const ReachOptions& options, int n);

}  // namespace tie
