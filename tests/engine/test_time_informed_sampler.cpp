// Algorithm 1 (scalar reference): every non-fallback sample lies in F(t) ∩ B(T - t) at the grid
// points the sampler uses and in the state bounds; fallbacks are counted; a seeded run is
// reproducible sample by sample; the samples are uniform over the intersection.
#include <gtest/gtest.h>

#include "test_support.hpp"
#include "tie/engine/time_informed_sampler.hpp"

namespace tie {
namespace {

class ShippedSampler : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedSampler, NonFallbackSamplesAreInBothSetsAndTheBounds) {
  const Problem p = test::shippedProblem(GetParam());
  const PlanConfig config = test::shippedConfig(GetParam());
  const ReachLibrary lib = ReachLibrary::build(p, ReachOptions::fromParams(config.tie));
  TimeInformedSampler sampler(lib, p.state_bounds, config.tie.n_s);
  // A cost a little above the straight-line time scale of the problem.
  const double T = 12.0;
  int fallbacks = 0;
  for (std::uint64_t i = 0; i < 2000; ++i) {
    const InformedSample s = sampler.sample(T, 99, i);
    ASSERT_GE(s.t, 0.0);
    ASSERT_LE(s.t, T);
    ASSERT_TRUE(p.state_bounds.contains(s.x));
    if (s.fallback) {
      ++fallbacks;
      continue;
    }
    EXPECT_TRUE(lib.forward(lib.nearestIndex(s.t)).contains(s.x));
    EXPECT_TRUE(lib.backward(lib.nearestIndex(T - s.t)).contains(s.x));
  }
  EXPECT_EQ(sampler.calls(), 2000u);
  EXPECT_EQ(sampler.fallbacks(), static_cast<std::uint64_t>(fallbacks));
}

INSTANTIATE_TEST_SUITE_P(Problems, ShippedSampler, ::testing::ValuesIn(test::kShippedProblems));

TEST(TimeInformedSampler, SeededRunsAreReproducibleSampleBySample) {
  const Problem p = test::shippedProblem("quadrotor_free");
  const PlanConfig config = test::shippedConfig("quadrotor_free");
  const ReachLibrary lib = ReachLibrary::build(p, ReachOptions::fromParams(config.tie));
  // Sampler a draws indices in order; b draws them in reverse, after other samples: sample i
  // depends on (seed, i) only.
  TimeInformedSampler a(lib, p.state_bounds, 10), b(lib, p.state_bounds, 10);
  std::vector<InformedSample> forward, backward(200);
  for (std::uint64_t i = 0; i < 200; ++i) forward.push_back(a.sample(6.0, 5, i));
  for (std::uint64_t i = 200; i-- > 0;) backward[i] = b.sample(6.0, 5, i);
  for (std::size_t i = 0; i < 200; ++i) {
    EXPECT_EQ(forward[i].x, backward[i].x);
    EXPECT_EQ(forward[i].t, backward[i].t);
    EXPECT_EQ(forward[i].fallback, backward[i].fallback);
  }
  // and a different seed gives different samples.
  EXPECT_NE(a.sample(6.0, 6, 0).x, forward[0].x);
}

TEST(TimeInformedSampler, FallsBackWhenTheSetsDoNotMeet) {
  // Below the minimum time F(t) and B(T - t) are disjoint (toy2d: the start and goal are 6 apart
  // and the speed is bounded), so every call must fall back to a uniform state.
  const Problem p = test::shippedProblem("toy2d");
  const PlanConfig config = test::shippedConfig("toy2d");
  const ReachLibrary lib = ReachLibrary::build(p, ReachOptions::fromParams(config.tie));
  TimeInformedSampler sampler(lib, p.state_bounds, 5);
  for (std::uint64_t i = 0; i < 200; ++i) EXPECT_TRUE(sampler.sample(1.0, 3, i).fallback);
  EXPECT_EQ(sampler.fallbacks(), 200u);
  EXPECT_DOUBLE_EQ(sampler.fallbackRatio(), 1.0);
}

TEST(TimeInformedSampler, SamplesAreUniformOverTheIntersection) {
  // Lines 3-13 at fixed sets (toy2d, t = 5, T = 10) against plain accept-reject from the state
  // box: the two sample clouds have the same mean and spread on each axis.
  const Problem p = test::shippedProblem("toy2d");
  const PlanConfig config = test::shippedConfig("toy2d");
  const ReachLibrary lib = ReachLibrary::build(p, ReachOptions::fromParams(config.tie));
  const ReachSet& F = lib.forward(50);
  const ReachSet& B = lib.backward(50);
  const int N = 20000;
  RandomStream rng(1, 2);
  std::vector<Eigen::VectorXd> ref, ours;
  while (static_cast<int>(ref.size()) < N) {
    const Eigen::VectorXd x = sampleBox(rng, p.state_bounds.lower, p.state_bounds.upper);
    if (F.contains(x) && B.contains(x)) ref.push_back(x);
  }
  Eigen::VectorXd x;
  while (static_cast<int>(ours.size()) < N) {
    ASSERT_GT(sampleIntersection(F, B, p.state_bounds, 1000, rng, x), 0);
    ours.push_back(x);
  }
  for (int axis = 0; axis < 2; ++axis) {
    double mean_ref = 0, mean_ours = 0, var_ref = 0, var_ours = 0;
    for (int i = 0; i < N; ++i) {
      mean_ref += ref[i][axis] / N;
      mean_ours += ours[i][axis] / N;
    }
    for (int i = 0; i < N; ++i) {
      var_ref += std::pow(ref[i][axis] - mean_ref, 2) / N;
      var_ours += std::pow(ours[i][axis] - mean_ours, 2) / N;
    }
    EXPECT_NEAR(mean_ours, mean_ref, 5 * std::sqrt(2 * var_ref / N)) << "axis " << axis;
    EXPECT_NEAR(var_ours / var_ref, 1.0, 0.06) << "axis " << axis;
  }
}

}  // namespace
}  // namespace tie
