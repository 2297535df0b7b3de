// Algorithm 2 keeps every state that can reach the goal within T - t, including when it arrives
// between grid points, and rejects states that provably cannot. The paper's literal grid (no goal
// inflation, tau in {t + delta, ..., T}) drops some of the former; ours drops none.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "test_support.hpp"
#include "tie/engine/reach_library.hpp"
#include "tie/engine/vertex_inclusion.hpp"

namespace tie {
namespace {

struct HeldOut {
  Eigen::VectorXd x;
  double h;  // the time at which its trajectory reaches the goal (not a grid multiple)
};

// States from which a random admissible control (half bang-bang) reaches the goal ball at a
// random continuous time h: simulate the reversed dynamics from a point of the goal for h.
std::vector<HeldOut> statesThatReachTheGoal(const Problem& p, double max_h, int count,
                                            std::uint64_t seed) {
  std::vector<HeldOut> out;
  for (int i = 0; i < count; ++i) {
    RandomStream rng(seed, i);
    const Eigen::VectorXd y = test::goalPoint(p, rng, i % 2 == 0);
    const double h = rng.uniform(0.0, max_h);
    const auto zs =
        test::simulateOnGrid(p.system, -1.0, y, h, 1, i % 4 < 2, rng, i % 3 == 0 ? 0.3 : 2.0);
    out.push_back({zs[1], h});
  }
  return out;
}

class ShippedInclusion : public ::testing::TestWithParam<std::string> {};

void expectKeepsEveryImprovingState(const Problem& p, const ReachOptions& options, int count) {
  const ReachLibrary lib = ReachLibrary::build(p, options);
  const VertexInclusion inclusion(lib);
  const auto states = statesThatReachTheGoal(p, lib.horizon() - 1.0, count, 41);
  RandomStream rng(43, 0);
  int rejected = 0;
  for (std::size_t i = 0; i < states.size(); ++i) {
    const double t = rng.uniform(0.0, 10.0);
    // Half exactly on time (T - t = h, the hardest case), half with a slack below delta.
    const double slack = i % 2 ? 0.0 : rng.uniform(0.0, lib.delta());
    const double T = t + states[i].h + slack;
    if (!inclusion.include(states[i].x, t, T)) ++rejected;
  }
  EXPECT_EQ(rejected, 0) << p.name << ": improving states rejected";
}

TEST_P(ShippedInclusion, KeepsEveryStateThatCanReachTheGoalInTime) {
  expectKeepsEveryImprovingState(test::shippedProblem(GetParam()),
                                 test::shippedReachOptions(GetParam()), 3000);
}

TEST_P(ShippedInclusion, RejectsStatesThatProvablyCannot) {
  // Gronwall: from x, in time s the state moves at most beta_x (e^{||A|| s} - 1)/||A|| with
  // beta_x = ||A x + B p + c|| + max ||B (u - p)||. The test horizons reach s = T - t + delta from
  // the inflated goal, so a state farther than that from the inflated goal cannot be in any of
  // the exact sets Alg. 2 tests.
  const Problem p = test::shippedProblem(GetParam());
  const PlanConfig config = test::shippedConfig(GetParam());
  const ReachLibrary lib = ReachLibrary::build(p, ReachOptions::fromParams(config.tie));
  const VertexInclusion inclusion(lib);
  const double normA = spectralNorm(p.system.A);
  const Eigen::VectorXd mid = p.system.controls.middle();
  RandomStream rng(47, 0);
  int cannot = 0, accepted = 0;
  for (int i = 0; i < 20000 && cannot < 2000; ++i) {
    const Eigen::VectorXd x = sampleBox(rng, p.state_bounds.lower, p.state_bounds.upper);
    const double t = rng.uniform(0.0, 5.0), T = t + rng.uniform(0.0, 3.0);
    const double s = T - t + lib.delta();
    const double beta =
        (p.system.A * x + p.system.B * mid + p.system.c).norm() + p.system.maxInputSpeed();
    const double reach = normA > 0 ? beta * std::expm1(normA * s) / normA : beta * s;
    if ((x - p.goal.center).norm() - lib.inflatedGoal().axes.maxCoeff() <= reach) continue;
    ++cannot;
    if (inclusion.include(x, t, T)) ++accepted;
  }
  EXPECT_GT(cannot, 100);
  EXPECT_EQ(accepted, 0) << p.name << ": accepted states that cannot reach the goal in time";
}

INSTANTIATE_TEST_SUITE_P(Problems, ShippedInclusion, ::testing::ValuesIn(test::kShippedProblems));

TEST(VertexInclusion, UnseenProblemsKeepEveryImprovingState) {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    expectKeepsEveryImprovingState(test::randomProblem(seed), test::randomReachOptions(), 1000);
  }
}

TEST(VertexInclusion, GoalsOnSomeCoordinatesKeepEveryImprovingState) {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    expectKeepsEveryImprovingState(test::randomPartialGoalProblem(seed), test::randomReachOptions(),
                                   1000);
  }
  const ProblemFile kinopax = test::shippedFile("benchmarks/kinopax_empty");
  expectKeepsEveryImprovingState(kinopax.problem, ReachOptions::fromParams(kinopax.config.tie),
                                 2000);
}

TEST(VertexInclusion, ThePapersLiteralGridDropsImprovingStatesAndOursDoesNot) {
  const Problem p = test::shippedProblem("toy2d");
  const PlanConfig config = test::shippedConfig("toy2d");
  ReachOptions literal_options = ReachOptions::fromParams(config.tie);
  literal_options.inflate_goal = false;
  const ReachLibrary literal_lib = ReachLibrary::build(p, literal_options);
  const ReachLibrary sound_lib = ReachLibrary::build(p, ReachOptions::fromParams(config.tie));
  const VertexInclusion paper(literal_lib, TauGrid::paper), ours(sound_lib, TauGrid::sound);
  const auto states = statesThatReachTheGoal(p, 12.0, 4000, 53);
  int paper_drops = 0, our_drops = 0;
  for (const auto& s : states) {
    const double t = 1.0, T = t + s.h;  // the trajectory arrives exactly at T
    paper_drops += !paper.include(s.x, t, T);
    our_drops += !ours.include(s.x, t, T);
  }
  EXPECT_GT(paper_drops, 0) << "the literal grid should lose states arriving between grid points";
  EXPECT_EQ(our_drops, 0);
  RecordProperty("paper_drops", paper_drops);
}

TEST(VertexInclusion, RejectsCostToComeAboveTheBestCost) {
  const Problem p = test::shippedProblem("toy2d");
  const PlanConfig config = test::shippedConfig("toy2d");
  const ReachLibrary lib = ReachLibrary::build(p, ReachOptions::fromParams(config.tie));
  const VertexInclusion inclusion(lib);
  EXPECT_FALSE(inclusion.include(p.goal.center, 10.0001, 10.0));
  EXPECT_TRUE(inclusion.include(p.goal.center, 10.0, 10.0));  // k = 0: the inflated goal itself
}

TEST(VertexInclusion, HorizonsBeyondTheLibraryAreKept) {
  const Problem p = test::shippedProblem("toy2d");
  const PlanConfig config = test::shippedConfig("toy2d");
  const ReachLibrary lib = ReachLibrary::build(p, ReachOptions::fromParams(config.tie));
  const VertexInclusion inclusion(lib);
  int first = 0, last = 0;
  bool beyond = false;
  inclusion.horizonRange(0.0, lib.horizon() + 1.0, first, last, beyond);
  EXPECT_TRUE(beyond);
  EXPECT_EQ(last, lib.lastIndex());
  EXPECT_TRUE(inclusion.include(Eigen::Vector2d(-4.9, 2.9), 0.0, lib.horizon() + 1.0));
}

// ReachLibrary::lowerBound is the first grid point whose backward set holds the start, i.e. the
// smallest cost bound at which Alg. 2 keeps the start itself (one grid step and a half less
// rejects it); -1 for a state no backward set holds.
TEST(ReachLibraryLowerBound, IsTheFirstBackwardSetHoldingTheStart) {
  for (const std::string name : {"toy2d", "eightd", "quadrotor"}) {
    const Problem p = test::shippedProblem(name);
    const PlanConfig config = test::shippedConfig(name);
    const ReachLibrary lib = ReachLibrary::build(p, ReachOptions::fromParams(config.tie));
    const double bound = lib.lowerBound(p.start);
    const int k = lib.nearestIndex(bound);
    ASSERT_GE(k, 2) << name;
    EXPECT_EQ(bound, k * lib.delta()) << name;
    EXPECT_TRUE(lib.backward(k).contains(p.start)) << name;
    for (int j = 0; j < k; ++j) EXPECT_FALSE(lib.backward(j).contains(p.start)) << name << " " << j;
    const VertexInclusion inclusion(lib);
    EXPECT_TRUE(inclusion.include(p.start, 0.0, bound)) << name;
    EXPECT_FALSE(inclusion.include(p.start, 0.0, bound - 1.5 * lib.delta())) << name;
  }
  const Problem p = test::shippedProblem("toy2d");
  const PlanConfig config = test::shippedConfig("toy2d");
  const ReachLibrary lib = ReachLibrary::build(p, ReachOptions::fromParams(config.tie));
  Eigen::VectorXd far = p.state_bounds.upper;
  far.array() += 1e6;
  EXPECT_EQ(lib.lowerBound(far), -1.0);
  try {
    lib.lowerBound(Eigen::VectorXd::Zero(3));
    ADD_FAILURE() << "no exception for a start of the wrong dimension";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "ReachLibrary::lowerBound: the start has 3 coordinates, the library 2");
  }
}

}  // namespace
}  // namespace tie
