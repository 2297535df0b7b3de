// What ends a run besides its budget: the vertex cap (with its reason in PlanResult::stopped, the
// tree never past it), a start inside the goal (a plan of cost 0, nothing planned), and a stop
// inside a round (a large round is cut after the slots extended so far; an iteration budget never
// cuts one).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "planner_support.hpp"
#include "tie/planners/batch_sst.hpp"
#include "tie/planners/problem_validity_checker.hpp"
#include "tie/planners/strategy_registry.hpp"

namespace tie {
namespace {

TEST(PlannerBudgets, TheVertexCapStopsTheRunWithItsReason) {
  const ProblemFile f = test::shippedFile("toy2d");
  for (const int batch : {1, 64}) {
    PlanSetup setup(f.problem, f.config);
    setup.setStrategy("uniform");
    setup.settings().iterations = 1'000'000;
    setup.settings().batch = batch;
    setup.settings().max_vertices = 500;
    const PlanResult r = setup.solve();
    SCOPED_TRACE(batch);
    EXPECT_LE(r.stats.vertices, 500u);
    EXPECT_LT(r.stats.iterations, 1'000'000u);
    EXPECT_EQ(r.stopped, "the tree reached its cap of 500 vertices (about " +
                             std::to_string(BatchSST::vertexBytes(2, 1)) + " bytes each)");
  }
  // Without a cap the same budget runs to its end.
  PlanSetup setup(f.problem, f.config);
  setup.setStrategy("uniform");
  setup.settings().iterations = 2000;
  const PlanResult r = setup.solve();
  EXPECT_EQ(r.stats.iterations, 2000u);
  EXPECT_EQ(r.stopped, "");
}

TEST(PlannerBudgets, AStopInsideALargeRoundEndsItEarly) {
  const ProblemFile f = test::shippedFile("chain12");
  for (const int threads : {1, 2}) {
    PlanSetup setup(f.problem, f.config);
    setup.setStrategy("uniform");
    setup.settings().batch = 65536;
    setup.settings().threads = threads;
    // False before the first round, true at the first check inside it: a clock that runs out
    // there, without timing anything.
    int calls = 0;
    setup.settings().stop = [&] { return ++calls > 1; };
    const PlanResult r = setup.solve();
    SCOPED_TRACE(threads);
    EXPECT_GT(r.stats.iterations, 0u);
    EXPECT_LT(r.stats.iterations, 65536u / 8) << "the round stopped after its first chunk";
    EXPECT_EQ(calls, 3) << "before the round, inside it, before the next";
    EXPECT_LE(r.stats.vertices, r.stats.iterations + 1);
  }
}

TEST(PlannerBudgets, AnIterationBudgetNeverCutsARound) {
  // Rounds of several chunks, a budget that ends inside the second round: the same plan for one
  // and two threads, every iteration of the budget run.
  const ProblemFile f = test::shippedFile("toy2d");
  std::vector<PlanResult> runs;
  for (const int threads : {1, 2}) {
    PlanSetup setup(f.problem, f.config);
    setup.setStrategy("uniform");
    setup.settings().batch = 5000;
    setup.settings().iterations = 7500;
    setup.settings().threads = threads;
    setup.settings().seed = 4;
    runs.push_back(setup.solve());
    EXPECT_EQ(runs.back().stats.iterations, 7500u);
  }
  EXPECT_EQ(runs[0].stats.vertices, runs[1].stats.vertices);
  EXPECT_EQ(runs[0].stats.candidates, runs[1].stats.candidates);
  EXPECT_EQ(runs[0].solved, runs[1].solved);
  EXPECT_EQ(runs[0].cost, runs[1].cost);
}

TEST(PlannerBudgets, VertexBytesGrowWithTheDimensions) {
  EXPECT_GT(BatchSST::vertexBytes(12, 4), BatchSST::vertexBytes(2, 1));
  EXPECT_GE(BatchSST::vertexBytes(2, 1), std::size_t(8 * (2 * 2 + 1)));
}

TEST(PlannerBudgets, AStartInTheGoalIsAPlanOfCostZero) {
  ProblemFile f = test::shippedFile("toy2d");
  f.problem.start = f.problem.goal.center;
  for (const std::string& strategy : strategyNames()) {
    const ProblemValidityChecker validity(f.problem);
    const PlanResult r = test::planWith(f.problem, f.config, validity, strategy, 1000, 1, 16, 2);
    SCOPED_TRACE(strategy);
    ASSERT_TRUE(r.solved);
    EXPECT_EQ(r.cost, 0.0);
    EXPECT_TRUE(r.controls.empty());
    ASSERT_EQ(r.states.size(), 1u);
    EXPECT_EQ(r.states[0], f.problem.start);
    EXPECT_EQ(r.stats.iterations, 0u) << "nothing can improve a plan of cost 0";
  }
}

}  // namespace
}  // namespace tie
