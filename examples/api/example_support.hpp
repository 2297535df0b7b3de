#pragma once
// Shared by the examples/api programs (none of it is quoted in docs/api.md): the check that
// counts failures, and the 1-D double integrator several of them plan on. docs/api.md's sections
// build their problems in the quoted code itself where that is the point of the section.
#include <Eigen/Dense>
#include <cstdio>

#include "tie/engine/problem.hpp"
#include "tie/engine/reach_library.hpp"

namespace example {

inline int failures = 0;

// Prints "ok: what" or "FAILED: what"; main returns exitStatus().
inline void check(bool ok, const char* what) {
  std::printf("%s: %s\n", ok ? "ok" : "FAILED", what);
  if (!ok) ++failures;
}
inline int exitStatus() {
  return failures == 0 ? 0 : 1;
}

// p'' = u, |u| <= 1, from rest at p = 0 to the ball of radius 0.3 around rest at p = 4 (4 s to the
// goal point by bang-bang), p in [-2, 6], p' in [-3, 3], no obstacles.
inline tie::Problem doubleIntegrator() {
  tie::Problem problem;
  problem.name = "double_integrator";
  problem.system.A = (Eigen::MatrixXd(2, 2) << 0.0, 1.0, 0.0, 0.0).finished();
  problem.system.B = (Eigen::MatrixXd(2, 1) << 0.0, 1.0).finished();
  problem.system.c = Eigen::VectorXd::Zero(2);
  problem.system.controls = tie::ControlSet::makeBox(Eigen::VectorXd::Constant(1, -1.0),
                                                     Eigen::VectorXd::Constant(1, 1.0));
  problem.state_bounds.lower = Eigen::Vector2d(-2.0, -3.0);
  problem.state_bounds.upper = Eigen::Vector2d(6.0, 3.0);
  problem.start = Eigen::Vector2d(0.0, 0.0);
  problem.goal.center = Eigen::Vector2d(4.0, 0.0);
  problem.goal.radius = 0.3;
  return problem;
}

// The library options of a horizon of `horizon` seconds, the rest the defaults.
inline tie::ReachOptions horizonOptions(double horizon) {
  tie::ReachOptions options;
  options.horizon = horizon;
  return options;
}

}  // namespace example
