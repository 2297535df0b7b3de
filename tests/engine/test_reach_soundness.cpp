// Monte Carlo soundness: no state reached by a random admissible control (half of them
// bang-bang, switching at random times, simulated exactly) is ever outside its stored set.
// Forward sets from the start; backward sets (of the NON-inflated goal, the stricter test) from
// random points of the goal ball under the time-reversed dynamics.
#include <gtest/gtest.h>

#include "test_support.hpp"
#include "tie/engine/input_error.hpp"
#include "tie/engine/reach_library.hpp"

namespace tie {
namespace {

struct Escapes {
  long checked = 0, escaped = 0;
  double worst = 0.0;  // largest normalised distance seen (1 = on a member's boundary)
};

Escapes checkForward(const Problem& p, const ReachLibrary& lib, int trajectories,
                     std::uint64_t seed) {
  Escapes e;
  for (int i = 0; i < trajectories; ++i) {
    RandomStream rng(seed, i);
    const auto xs = test::simulateOnGrid(p.system, +1.0, p.start, lib.delta(), lib.lastIndex(),
                                         i % 2 == 0, rng, i % 4 < 2 ? 0.5 : 3.0);
    for (int k = 0; k <= lib.lastIndex(); ++k) {
      ++e.checked;
      for (const auto& member : lib.forward(k).members())
        e.worst = std::max(e.worst, member.normalizedDistance2(xs[k]));
      if (!lib.forward(k).contains(xs[k])) ++e.escaped;
    }
  }
  return e;
}

Escapes checkBackward(const Problem& p, const ReachLibrary& lib, int trajectories,
                      std::uint64_t seed) {
  Escapes e;
  for (int i = 0; i < trajectories; ++i) {
    RandomStream rng(seed, 100000 + i);
    const Eigen::VectorXd y = test::goalPoint(p, rng, i % 3 == 0);  // a third on its boundary
    const auto zs = test::simulateOnGrid(p.system, -1.0, y, lib.delta(), lib.lastIndex(),
                                         i % 2 == 0, rng, i % 4 < 2 ? 0.5 : 3.0);
    for (int k = 0; k <= lib.lastIndex(); ++k) {
      ++e.checked;
      for (const auto& member : lib.backward(k).members())
        e.worst = std::max(e.worst, member.normalizedDistance2(zs[k]));
      if (!lib.backward(k).contains(zs[k])) ++e.escaped;
    }
  }
  return e;
}

void expectSound(const Problem& p, ReachOptions opt, int trajectories) {
  opt.inflate_goal = false;  // the recursion itself must contain the exact sets
  const ReachLibrary lib = ReachLibrary::build(p, opt);
  const Escapes f = checkForward(p, lib, trajectories, 17);
  const Escapes b = checkBackward(p, lib, trajectories, 23);
  EXPECT_GE(f.checked, 10000);
  EXPECT_GE(b.checked, 10000);
  EXPECT_EQ(f.escaped, 0) << p.name << " forward, " << toString(opt.method) << " worst " << f.worst;
  EXPECT_EQ(b.escaped, 0) << p.name << " backward, " << toString(opt.method) << " worst "
                          << b.worst;
  // The sets are not absurdly loose either: some trajectory comes close to a boundary.
  if (opt.method == ReachMethod::ellipsoid) {
    EXPECT_GT(f.worst, 0.25) << p.name;
    EXPECT_GT(b.worst, 0.25) << p.name;
  }
  ::testing::Test::RecordProperty(p.name + "_forward_worst", std::to_string(f.worst));
}

class ShippedSoundness : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedSoundness, EllipsoidLibraryContainsEverySimulatedState) {
  const Problem p = test::shippedProblem(GetParam());
  const PlanConfig config = test::shippedConfig(GetParam());
  // 60 trajectories x (horizon/delta + 1) grid states >= 1.2e4 states each way.
  expectSound(p, ReachOptions::fromParams(config.tie), 60);
}

TEST_P(ShippedSoundness, TraceOnlyAndSphereLibrariesAreSoundToo) {
  const Problem p = test::shippedProblem(GetParam());
  const PlanConfig config = test::shippedConfig(GetParam());
  ReachOptions opt = ReachOptions::fromParams(config.tie);
  opt.directions = 0;
  expectSound(p, opt, 60);
  opt.method = ReachMethod::sphere;
  expectSound(p, opt, 60);
}

INSTANTIATE_TEST_SUITE_P(Problems, ShippedSoundness, ::testing::ValuesIn(test::kShippedProblems));

// A goal on some coordinates: the backward sets start from an ellipsoid around goal ∩ bounds
// (outerGoalEllipsoid), and every trajectory into that set, from the ball's boundary and the
// bounds' corners too, stays inside them. Kino-PAX's position goal, and random problems with a
// random subset of goal coordinates.
TEST(PartialGoalSoundness, KinoPaxPositionGoal) {
  const ProblemFile f = test::shippedFile("benchmarks/kinopax_empty");
  ASSERT_EQ(f.problem.goal.indices, (std::vector<int>{0, 1, 2}));
  expectSound(f.problem, ReachOptions::fromParams(f.config.tie), 60);
}

class PartialGoalSoundness : public ::testing::TestWithParam<int> {};

TEST_P(PartialGoalSoundness, RandomSystemsHaveNoEscapes) {
  const Problem p = test::randomPartialGoalProblem(static_cast<std::uint64_t>(GetParam()));
  ReachOptions opt = test::randomReachOptions();
  opt.directions = 1 + GetParam() % 6;
  expectSound(p, opt, 200);
  opt.method = ReachMethod::sphere;
  expectSound(p, opt, 200);
}

INSTANTIATE_TEST_SUITE_P(Seeds, PartialGoalSoundness, ::testing::Range(1, 9));

TEST(OuterGoalEllipsoid, ContainsGoalInsideTheBoundsAndIsTheBallForAFullGoal) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Problem p = test::randomPartialGoalProblem(seed);
    const AxisEllipsoid e = outerGoalEllipsoid(p.goal, p.state_bounds);
    for (int i = 0; i < 2000; ++i) {
      RandomStream rng(seed, i);
      const Eigen::VectorXd x = test::goalPoint(p, rng, i % 2 == 0);
      ASSERT_TRUE(p.goal.contains(x) || i % 2 == 0);
      EXPECT_TRUE(e.contains(x)) << p.name << " point " << x.transpose();
    }
  }
  const Problem full = test::randomProblem(3);
  const AxisEllipsoid ball = outerGoalEllipsoid(full.goal, full.state_bounds);
  EXPECT_EQ(ball.center, full.goal.center);
  EXPECT_EQ(ball.axes, Eigen::VectorXd::Constant(full.dimension(), full.goal.radius));
}

TEST(ReachLibrary, AGoalOnSomeCoordinatesNeedsTheProblemsBounds) {
  const Problem p = test::randomPartialGoalProblem(2);
  try {
    ReachLibrary::build(p.system, p.start, p.goal, test::randomReachOptions());
    ADD_FAILURE() << "no exception";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "reach: goal.indices: a goal on some coordinates needs the state bounds (its free "
                 "coordinates range over them): build the library from the Problem");
  }
  EXPECT_NO_THROW(ReachLibrary::build(p, test::randomReachOptions()));
}

class UnseenSoundness : public ::testing::TestWithParam<int> {};

TEST_P(UnseenSoundness, RandomSystemsHaveNoEscapes) {
  const Problem p = test::randomProblem(static_cast<std::uint64_t>(GetParam()));
  ReachOptions opt = test::randomReachOptions();
  opt.directions = 1 + GetParam() % 6;
  // horizon 5 s, delta 0.1: 51 grid states per trajectory.
  expectSound(p, opt, 200);
}

INSTANTIATE_TEST_SUITE_P(Seeds, UnseenSoundness, ::testing::Range(1, 13));

TEST(ReachLibrary, GoalInflationMatchesTheDocumentedMoonLanderValue) {
  // docs/reachability.md section 5: rho ~ 0.37 for the moon-lander with A x_g (not ||A|| ||x_g||).
  const Problem p = test::shippedProblem("moonlander");
  EXPECT_NEAR(goalInflation(p.system, outerGoalEllipsoid(p.goal, p.state_bounds), 0.1), 0.37, 0.02);
}

TEST(ReachLibrary, InflatedGoalContainsEveryShortMotionFromTheGoal) {
  for (const auto& name : test::kShippedProblems) {
    const Problem p = test::shippedProblem(name);
    const PlanConfig config = test::shippedConfig(name);
    const double rho =
        goalInflation(p.system, outerGoalEllipsoid(p.goal, p.state_bounds), config.tie.delta);
    for (int i = 0; i < 300; ++i) {
      RandomStream rng(5, i);
      Eigen::VectorXd z = sampleUnitBall(rng, p.dimension());
      if (i % 2) z.normalize();
      const Eigen::VectorXd y = p.goal.center + p.goal.radius * z;
      const auto xs =
          test::simulateOnGrid(p.system, +1.0, y, config.tie.delta / 7, 7, true, rng, 0.03);
      for (const auto& x : xs) EXPECT_LE((x - p.goal.center).norm(), p.goal.radius + rho) << name;
    }
  }
}

}  // namespace
}  // namespace tie

namespace tie {
namespace {

TEST(ReachLibrary, AnOverflowingSystemIsRefusedBeforeTheBuild) {
  // x' = 40 x overflows double within a few seconds. The library once found out half-way (a
  // member that was no longer positive definite); the growth bound of engine/limits.hpp refuses
  // it before anything is allocated, with the bound that failed.
  Problem p;
  p.system.A = Eigen::MatrixXd::Identity(1, 1) * 40.0;
  p.system.B = Eigen::MatrixXd::Ones(1, 1);
  p.system.c = Eigen::VectorXd::Zero(1);
  p.system.controls =
      ControlSet::makeBox(Eigen::VectorXd::Constant(1, -1), Eigen::VectorXd::Constant(1, 1));
  p.start = Eigen::VectorXd::Zero(1);
  p.goal = {Eigen::VectorXd::Constant(1, 1.0), 0.1, {}};
  ReachOptions opt;
  opt.horizon = 30.0;
  opt.directions = 0;
  try {
    (void)ReachLibrary::build(p, opt);
    FAIL() << "the build should have been refused";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "reach: horizon: the reachable sets over 30 s may reach a radius of inf "
                 "(Gronwall bound, ||A|| = 40), above the maximum of 1e+130");
  }
}

}  // namespace
}  // namespace tie
