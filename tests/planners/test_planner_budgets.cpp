// What ends a run besides its budget: the vertex cap (with its reason in PlanResult::stopped, the
// tree never past it) and a start inside the goal (a plan of cost 0, nothing planned).
#include <gtest/gtest.h>

#include <string>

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
