// The planner's exact steering (goal connection, path refinement) and directed controls: every
// steered path re-simulates valid through the independent oracles, no plan beats the minimum
// time with obstacles ignored (a sound lower bound), the steering finds the optimum where it is
// known, and the plans do not depend on the thread count.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "planner_support.hpp"
#include "sanitizer_build.hpp"
#include "tie/engine/zoh_steering.hpp"
#include "tie/planners/problem_validity_checker.hpp"
#include "tie/planners/strategy_registry.hpp"

namespace tie {
namespace {

const StrategyOptions kSteered{{"goal_connection", "on"}, {"refinement", "on"}};
// The paper's TIE: no steering.
const StrategyOptions kPaper{{"goal_connection", "off"}, {"refinement", "off"}};

PlanResult plan(const ProblemFile& f, const StrategyOptions& options, std::uint64_t iterations,
                int threads = 1, int batch = 16, std::uint64_t seed = 1) {
  const ProblemValidityChecker validity(f.problem);
  return test::planWith(f.problem, f.config, validity, "tie", iterations, seed, batch, threads,
                        options);
}

// The minimum time to the goal with obstacles ignored (ZohSteering::minimumTime at the planner's
// step, one step held at a time: a relaxation of every plan, whose controls are held longer).
MinimumTime minimumTime(const ProblemFile& f) {
  ZohSteering steering(f.problem.system, f.config.planner.step, f.problem.state_bounds);
  return steering.minimumTime(f.problem.start, SteerTarget::goal(f.problem.goal), 400);
}

class SteeredPlans : public ::testing::TestWithParam<std::string> {};

TEST_P(SteeredPlans, ValidResimulatedPathsNeverBelowTheLowerBound) {
  const ProblemFile f = test::shippedFile(GetParam());
  const MinimumTime bound = minimumTime(f);
  ASSERT_GE(bound.steps_lower, 0);
  for (const StrategyOptions& options :
       {kSteered, StrategyOptions{{"goal_connection", "on"}, {"refinement", "off"}},
        StrategyOptions{
            {"goal_connection", "off"}, {"refinement", "on"}, {"directed_controls", "4"}}}) {
    // With goal connection the plans solve early, and a sanitizer build runs a shorter budget;
    // without it (directed controls only) quadrotor needs the whole one.
    const bool connects = options.values().at("goal_connection") == "on";
    const PlanResult r = plan(f, options, connects ? tie_test::planBudget(40000, 15000) : 40000, 2);
    SCOPED_TRACE(GetParam() + " " + options.values().begin()->first);
    test::expectValidPlan(f.problem, f.config.planner, r);
    EXPECT_GE(r.cost, bound.lower - 1e-9) << "a plan faster than the minimum time";
    RecordProperty("cost_over_bound", std::to_string(r.cost / bound.lower));
  }
}

INSTANTIATE_TEST_SUITE_P(Shipped, SteeredPlans, ::testing::ValuesIn(test::kShippedProblems));

TEST(PlannerSteering, GoalConnectionAndRefinementDoTheirWork) {
  const ProblemFile f = test::shippedFile("quadrotor_free");
  const PlanResult off = plan(f, kPaper, 20000);
  const PlanResult on = plan(f, kSteered, 20000);
  ASSERT_TRUE(on.solved);
  EXPECT_EQ(off.stats.steer_attempts, 0u);
  EXPECT_EQ(off.stats.goal_connections + off.stats.refinements, 0u);
  EXPECT_GT(on.stats.steer_attempts, 0u);
  EXPECT_GT(on.stats.goal_connections, 0u);
  EXPECT_GT(on.stats.steer_lps, 0u);
  EXPECT_LE(on.cost, off.cost);
  // Both are TIE's defaults.
  const PlanResult defaults = plan(f, {}, 20000);
  EXPECT_EQ(defaults.cost, on.cost);
  EXPECT_EQ(defaults.stats.steer_lps, on.stats.steer_lps);
}

// quadrotor_free has no obstacles: its minimum time is the LP's, 2.75 s, and the steering
// reaches it (docs/steering.md).
TEST(PlannerSteering, ReachesTheKnownOptimumWithoutObstacles) {
  const ProblemFile f = test::shippedFile("quadrotor_free");
  const MinimumTime bound = minimumTime(f);
  ASSERT_EQ(bound.steps_lower, bound.steps_upper);  // lower = upper: the minimum is known
  const PlanResult r = plan(f, kSteered, 20000);
  test::expectValidPlan(f.problem, f.config.planner, r);
  EXPECT_LE(r.cost, 1.05 * bound.lower) << "bound " << bound.lower;
}

// A goal on some coordinates (Kino-PAX's: the position within 0.05, any velocity): the steering
// targets the exact set, every strategy's path ends in it and re-simulates valid, the steered plan
// reaches the LP's minimum (3.6 s obstacle-free; 4.2 s arriving at rest), and no plan beats it.
TEST(PlannerSteering, PositionGoalPlansEndInTheExactSetAndReachItsMinimum) {
  const ProblemFile f = test::shippedFile("benchmarks/kinopax_empty");
  ASSERT_TRUE(f.problem.goal.partial());
  const MinimumTime bound = minimumTime(f);
  ASSERT_EQ(bound.steps_lower, bound.steps_upper);
  EXPECT_NEAR(bound.lower, 3.6, 1e-9);
  const PlanResult steered = plan(f, kSteered, 20000);
  test::expectValidPlan(f.problem, f.config.planner, steered);
  EXPECT_LE(steered.cost, bound.lower + 1e-9) << "the steered plan misses the minimum";
  EXPECT_GE(steered.cost, bound.lower - 1e-9);
  const ProblemValidityChecker validity(f.problem);
  for (const std::string strategy : {"uniform", "tie"}) {
    const PlanResult r = test::planWith(f.problem, f.config, validity, strategy, 20000, 1, 16, 2,
                                        strategy == "tie" ? kPaper : StrategyOptions{});
    SCOPED_TRACE(strategy);
    test::expectValidPlan(f.problem, f.config.planner, r);
    EXPECT_GE(r.cost, bound.lower - 1e-9);
  }
}

TEST(PlannerSteering, IdenticalPlansForOneAndTwoThreads) {
  for (const std::string name : {"toy2d", "quadrotor"}) {
    const ProblemFile f = test::shippedFile(name);
    for (const StrategyOptions& options :
         {kSteered, StrategyOptions{{"directed_controls", "4"}, {"refinement", "off"}}}) {
      for (int batch : {1, 64}) {
        const PlanResult a = plan(f, options, 10000, 1, batch, 7);
        const PlanResult b = plan(f, options, 10000, 2, batch, 7);
        SCOPED_TRACE(name + " batch " + std::to_string(batch));
        test::expectSamePlan(a, b);
        EXPECT_EQ(a.stats.steer_lps, b.stats.steer_lps);
        EXPECT_EQ(a.stats.goal_connections, b.stats.goal_connections);
        EXPECT_EQ(a.stats.refinements, b.stats.refinements);
      }
    }
  }
}

// Among many obstacles most steers into the goal cross a wall. Goal connection backs off while
// they do (sst_steering.cpp): after f blocked attempts in a row it waits 2^f iterations, at most
// 2^12, and a success starts the ramp again. Between two successes L iterations apart that allows
// at most 13 + L / 4096 blocked attempts; without the backoff the connection tries whenever the
// LP budget lets it (about one attempt per 300 iterations here). The plan must solve (seed 1
// first does between 20000 and 25000 iterations): 40000 under a sanitizer.
TEST(PlannerSteering, GoalConnectionBacksOffWhileObstaclesBlockIt) {
  const ProblemFile f = test::shippedFile("benchmarks/kinopax_house");
  const std::uint64_t N = tie_test::planBudget(60000, 40000);
  const StrategyOptions connect_only{{"goal_connection", "on"}, {"refinement", "off"}};
  const PlanResult a = plan(f, connect_only, N, 1, 1);
  ASSERT_GT(a.stats.steer_blocked, 0u) << "no steer was blocked: the test shows nothing";
  EXPECT_LE(a.stats.steer_blocked, 13 * (a.stats.goal_connections + 1) + N / 4096);
  EXPECT_LE(a.stats.steer_blocked + a.stats.steer_found, a.stats.steer_attempts);
  test::expectValidPlan(f.problem, f.config.planner, a);
  // Counted in iterations: the same plan for any thread count.
  const PlanResult b = plan(f, connect_only, N, 2, 1);
  test::expectSamePlan(a, b);
  EXPECT_EQ(a.stats.steer_blocked, b.stats.steer_blocked);
  EXPECT_EQ(a.stats.steer_lps, b.stats.steer_lps);
}

TEST(PlannerSteering, UnknownFeatureValueIsRefusedWithItsValues) {
  const ProblemFile f = test::shippedFile("toy2d");
  try {
    plan(f, {{"directed_controls", "3"}}, 10);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "directed_controls: unknown value '3' (expected 1, 4 or 16)");
  }
}

}  // namespace
}  // namespace tie
