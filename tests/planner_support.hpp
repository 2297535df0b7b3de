#pragma once
// Independent checks of a planned path: re-simulation from the controls with a fresh
// zero-order hold, and a validity oracle that does not use FCL (separating-axis test of the
// robot rectangle against each obstacle rectangle).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <optional>
#include <string>

#include "test_support.hpp"
#include "tie/planners/batch_sst.hpp"
#include "tie/planners/plan_setup.hpp"

namespace tie::test {

using Corners = std::array<Eigen::Vector2d, 4>;

inline Corners rectangle(const Eigen::Vector2d& c, const Eigen::Vector2d& size, double angle) {
  const Eigen::Rotation2Dd R(angle);
  const Eigen::Vector2d h = size / 2;
  return {c + R * Eigen::Vector2d(-h.x(), -h.y()), c + R * Eigen::Vector2d(h.x(), -h.y()),
          c + R * Eigen::Vector2d(h.x(), h.y()), c + R * Eigen::Vector2d(-h.x(), h.y())};
}

// Closed rectangles overlap iff no edge normal of either separates them.
inline bool rectanglesOverlap(const Corners& a, const Corners& b) {
  for (const Corners* poly : {&a, &b}) {
    for (int i = 0; i < 4; ++i) {
      const Eigen::Vector2d e = (*poly)[(i + 1) % 4] - (*poly)[i];
      const Eigen::Vector2d axis(-e.y(), e.x());
      double amin = 1e300, amax = -1e300, bmin = 1e300, bmax = -1e300;
      for (const auto& p : a)
        amin = std::min(amin, axis.dot(p)), amax = std::max(amax, axis.dot(p));
      for (const auto& p : b)
        bmin = std::min(bmin, axis.dot(p)), bmax = std::max(bmax, axis.dot(p));
      if (amax < bmin || bmax < amin) return false;
    }
  }
  return true;
}

inline bool independentlyValid(const Problem& p, const Eigen::VectorXd& x) {
  if (!p.state_bounds.contains(x)) return false;
  for (const auto& b : p.obstacles.state_boxes)
    if (b.contains(x)) return false;
  if (p.obstacles.workspace) {
    const Workspace& w = *p.obstacles.workspace;
    const Corners robot =
        rectangle({x[w.x_index], x[w.y_index]}, w.robot_size, w.heading ? x[*w.heading] : 0.0);
    for (const auto& o : w.boxes)
      if (rectanglesOverlap(robot, rectangle(o.center, o.size, o.angle))) return false;
  }
  return true;
}

// Re-simulates the plan's controls from the start and checks every property a user relies on.
// A PlanSetup run with strategy `strategy` (its library built when it needs one) and `validity`
// (which must outlive the call), for a fixed iteration budget and seed.
inline PlanResult planWith(const Problem& p, const StateValidityChecker& validity,
                           const std::string& strategy, std::uint64_t iterations,
                           std::uint64_t seed, int batch, int threads) {
  PlanSetup setup(p);
  setup.setStrategy(strategy);
  setup.setValidityChecker(
      std::shared_ptr<const StateValidityChecker>(&validity, [](const StateValidityChecker*) {}));
  setup.settings().iterations = iterations;
  setup.settings().seed = seed;
  setup.settings().batch = batch;
  setup.settings().threads = threads;
  return setup.solve();
}

inline void expectValidPlan(const Problem& p, const PlanResult& r) {
  ASSERT_TRUE(r.solved) << p.name;
  const ZeroOrderHold zoh(p.system, r.step);
  Eigen::VectorXd x = p.start;
  double duration = 0.0;
  std::size_t k = 0;
  ASSERT_FALSE(r.states.empty());
  EXPECT_LT((r.states[0] - p.start).norm(), 1e-12);
  for (const auto& c : r.controls) {
    EXPECT_TRUE(p.system.controls.contains(c.u, 1e-12)) << "control outside U";
    EXPECT_GE(c.steps, p.planner.min_steps);
    EXPECT_LE(c.steps, p.planner.max_steps);
    for (int s = 0; s < c.steps; ++s) {
      x = zoh.apply(x, c.u);
      ++k;
      ASSERT_LT(k, r.states.size());
      EXPECT_LT((r.states[k] - x).norm(), 1e-9 * (1 + x.norm())) << "state " << k;
      EXPECT_TRUE(independentlyValid(p, x))
          << p.name << ": invalid state " << k << ": " << x.transpose();
    }
    duration += c.steps * r.step;
  }
  EXPECT_EQ(k + 1, r.states.size());
  EXPECT_TRUE(p.goal.contains(x)) << p.name << ": the path ends outside the goal ball";
  EXPECT_NEAR(r.cost, duration, 1e-9);
  for (std::size_t i = 1; i < r.progress.size(); ++i) {
    EXPECT_LT(r.progress[i].second, r.progress[i - 1].second) << "best cost increased";
    EXPECT_GE(r.progress[i].first, r.progress[i - 1].first);
  }
  if (!r.progress.empty()) {
    EXPECT_DOUBLE_EQ(r.progress.back().second, r.cost);
  }
}

}  // namespace tie::test
