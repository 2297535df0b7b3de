#pragma once
// Independent checks of a planned path: re-simulation from the controls with a fresh
// zero-order hold, and a validity oracle that does not use FCL (separating-axis tests of the
// robot rectangle against each obstacle rectangle, and of the robot box against each obstacle box
// in 3-D).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "sanitizer_build.hpp"
#include "test_support.hpp"
#include "tie/planners/batch_sst.hpp"
#include "tie/planners/plan_setup.hpp"
#include "tie/planners/strategy_registry.hpp"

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

// A box in 3-D: centre, edge lengths and the rotation of its axes.
struct OrientedBox {
  Eigen::Vector3d center, size;
  Eigen::Matrix3d axes;  // columns: the box's own x, y, z directions
};

// Z-Y-X roll / pitch / yaw written out entry by entry, independently of the library's
// rollPitchYawRotation (Eigen's AngleAxis products).
inline Eigen::Matrix3d rpyMatrix(double roll, double pitch, double yaw) {
  const double cr = std::cos(roll), sr = std::sin(roll), cp = std::cos(pitch), sp = std::sin(pitch),
               cy = std::cos(yaw), sy = std::sin(yaw);
  Eigen::Matrix3d R;
  R << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,  //
      sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,   //
      -sp, cp * sr, cp * cr;
  return R;
}

// The largest gap between the boxes' projections over the 15 separating axes of two boxes
// (their 3 + 3 face normals and the 9 cross products of their edges): > 0 iff the closed boxes
// are disjoint, <= 0 iff they overlap (touching counts as overlap).
inline double boxSeparation(const OrientedBox& a, const OrientedBox& b) {
  std::vector<Eigen::Vector3d> axes;
  for (int i = 0; i < 3; ++i) axes.push_back(a.axes.col(i));
  for (int i = 0; i < 3; ++i) axes.push_back(b.axes.col(i));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const Eigen::Vector3d c = a.axes.col(i).cross(b.axes.col(j));
      if (c.norm() > 1e-9) axes.push_back(c.normalized());  // parallel edges add nothing new
    }
  const auto radius = [](const OrientedBox& box, const Eigen::Vector3d& axis) {
    double r = 0;
    for (int i = 0; i < 3; ++i) r += box.size[i] / 2 * std::abs(box.axes.col(i).dot(axis));
    return r;
  };
  double gap = -1e300;
  for (const auto& axis : axes) {
    gap = std::max(gap,
                   std::abs((b.center - a.center).dot(axis)) - radius(a, axis) - radius(b, axis));
  }
  return gap;
}

// The body of a spatial workspace at state x, from the file's fields alone.
inline OrientedBox bodyBox(const Workspace3d& w, const Eigen::VectorXd& x) {
  const auto angle = [&](const std::optional<int>& i) { return i ? x[*i] : 0.0; };
  return {Eigen::Vector3d(x[w.position[0]], x[w.position[1]], x[w.position[2]]), w.robot_size,
          rpyMatrix(angle(w.roll), angle(w.pitch), angle(w.yaw))};
}

inline OrientedBox obstacleBox(const WorkspaceBox3d& b) {
  return {b.center, b.size, rpyMatrix(b.rpy.x(), b.rpy.y(), b.rpy.z())};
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
  if (p.obstacles.workspace3d) {
    const Workspace3d& w = *p.obstacles.workspace3d;
    const OrientedBox body = bodyBox(w, x);
    for (const auto& o : w.boxes)
      if (boxSeparation(body, obstacleBox(o)) <= 0) return false;
  }
  return true;
}

// A registry strategy made for `p` planned with `config` (the library, when it uses one, must
// outlive it).
inline std::unique_ptr<ExplorationStrategy> makeStrategy(const std::string& name, const Problem& p,
                                                         const PlanConfig& config,
                                                         const ReachLibrary* library,
                                                         const StrategyOptions& options = {}) {
  return tie::makeStrategy(findStrategy(name), StrategyContext{p, config, library}, options);
}

// Re-simulates the plan's controls from the start and checks every property a user relies on.
// A PlanSetup run with strategy `strategy` and its `options` (its library built when it needs one)
// and `validity` (which must outlive the call), for a fixed iteration budget and seed.
inline PlanResult planWith(const Problem& p, const PlanConfig& config,
                           const StateValidityChecker& validity, const std::string& strategy,
                           std::uint64_t iterations, std::uint64_t seed, int batch, int threads,
                           const StrategyOptions& options = {}) {
  PlanSetup setup(p, config);
  setup.setStrategy(strategy, options);
  setup.setValidityChecker(
      std::shared_ptr<const StateValidityChecker>(&validity, [](const StateValidityChecker*) {}));
  setup.settings().iterations = iterations;
  setup.settings().seed = seed;
  setup.settings().batch = batch;
  setup.settings().threads = threads;
  return setup.solve();
}

// Two runs that must have planned the same (e.g. 1 and 2 threads, same seed and budget): the same
// path, bit for bit, the same tree size and the same counters.
inline void expectSamePlan(const PlanResult& a, const PlanResult& b) {
  EXPECT_EQ(a.solved, b.solved);
  EXPECT_EQ(a.cost, b.cost);
  ASSERT_EQ(a.states.size(), b.states.size());
  for (std::size_t i = 0; i < a.states.size(); ++i) EXPECT_EQ(a.states[i], b.states[i]);
  EXPECT_EQ(a.stats.vertices, b.stats.vertices);
  EXPECT_EQ(a.stats.candidates, b.stats.candidates);
  EXPECT_EQ(a.stats.rejected_by_inclusion, b.stats.rejected_by_inclusion);
  EXPECT_EQ(a.stats.counters, b.stats.counters);
}

inline void expectValidPlan(const Problem& p, const PlannerParams& planner, const PlanResult& r) {
  // The budget in the message: a sanitizer build's smaller budget (tie_test::planBudget) that no
  // longer solves reads differently from a planner that does not.
  ASSERT_TRUE(r.solved) << p.name << ": unsolved after " << r.stats.iterations << " iterations"
                        << (tie_test::kSanitized ? " (a sanitizer build's budget)" : "");
  const ZeroOrderHold zoh(p.system, r.step);
  Eigen::VectorXd x = p.start;
  double duration = 0.0;
  std::size_t k = 0;
  ASSERT_FALSE(r.states.empty());
  EXPECT_LT((r.states[0] - p.start).norm(), 1e-12);
  for (const auto& c : r.controls) {
    EXPECT_TRUE(p.system.controls.contains(c.u, 1e-12)) << "control outside U";
    EXPECT_GE(c.steps, planner.min_steps);
    EXPECT_LE(c.steps, planner.max_steps);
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
