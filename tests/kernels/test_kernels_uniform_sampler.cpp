// The exactly uniform sampler with its default proposal: SamplerOptions{uniform} draws from fused
// proposals (resolveProposal), and at the costs of the shipped problems where the member proposal
// used to reach its guard (quadrotor T = 4 and 6, eightd T = 12, moonlander T = 5) no sample of
// seeds 1-20 falls back, the busiest sample staying far below the guard. Reaching the guard is an
// error of both the kernels and the engine's reference (the same EngineError), never a uniform
// sample of the bounds.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "sanitizer_build.hpp"
#include "test_support.hpp"
#include "tie/engine/input_error.hpp"
#include "tie/engine/sampler_options.hpp"
#include "tie/engine/uniform_time_informed_sampler.hpp"
#include "tie/kernels/batched_sampler.hpp"

namespace tie {
namespace {

TEST(KernelUniformSampler, DrawsFromFusedProposalsByDefault) {
  EXPECT_EQ(SamplerOptions{.sampler = SamplerKind::uniform}.resolvedProposal(),
            ProposalKind::fused);
  EXPECT_EQ(SamplerOptions{}.resolvedProposal(), ProposalKind::member);  // the paper's sampler
  const Problem p = test::shippedProblem("toy2d");
  const ReachLibrary lib =
      ReachLibrary::build(p, ReachOptions::fromParams(test::shippedConfig("toy2d").tie));
  const kernels::PackedLibrary packed(lib);
  const kernels::BatchedSampler batched(packed, p.state_bounds,
                                        SamplerOptions{.sampler = SamplerKind::uniform});
  EXPECT_EQ(batched.options().proposal, ProposalKind::fused);
  EXPECT_EQ(
      UniformTimeInformedSampler(lib, p.state_bounds, ProposalKind::automatic).proposals().kind(),
      ProposalKind::fused);
}

struct GuardCase {
  std::string problem;
  double T;
};

TEST(KernelUniformSampler, NeverReachesItsGuardAtTheCostsThatUsedTo) {
  const std::size_t per_seed = tie_test::oracleCount(2000);
  for (const GuardCase& c : std::vector<GuardCase>{
           {"quadrotor", 4.0}, {"quadrotor", 6.0}, {"eightd", 12.0}, {"moonlander", 5.0}}) {
    const Problem p = test::shippedProblem(c.problem);
    const ReachLibrary lib =
        ReachLibrary::build(p, ReachOptions::fromParams(test::shippedConfig(c.problem).tie));
    const kernels::PackedLibrary packed(lib);
    const SamplerOptions options{.sampler = SamplerKind::uniform};
    const kernels::BatchedSampler batched(packed, p.state_bounds, options);
    const int n = lib.dimension();
    std::vector<double> x(per_seed * n), t(per_seed);
    std::vector<std::uint8_t> fallback(per_seed);
    std::vector<std::int32_t> attempts(per_seed), candidates(per_seed);
    const kernels::SampleOutputView out(x, n, t, fallback, attempts, candidates);
    tbb::task_arena two(2);
    std::int32_t busiest = 0;
    double total = 0.0;
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      EXPECT_EQ(batched.sampleParallel(c.T, seed, 0, out, &two), 0u)
          << c.problem << " T = " << c.T << " seed " << seed;
      for (const std::int32_t k : candidates) total += k, busiest = std::max(busiest, k);
    }
    // Far from the guard: a sample's candidates are geometric with the acceptance below, so
    // reaching 10^5 has probability (1 - acceptance)^100000.
    EXPECT_LT(busiest, options.max_candidates / 10) << c.problem << " T = " << c.T;
    std::cout << "[ uniform ] " << c.problem << " T = " << c.T << ": " << 20 * per_seed
              << " samples, " << total / double(20 * per_seed)
              << " candidates per sample on average, at most " << busiest << "\n";
  }
}

TEST(KernelUniformSampler, ReachingTheGuardIsAnError) {
  const Problem p = test::shippedProblem("quadrotor");
  const ReachLibrary lib =
      ReachLibrary::build(p, ReachOptions::fromParams(test::shippedConfig("quadrotor").tie));
  const kernels::PackedLibrary packed(lib);
  // Member proposals keep about one candidate in 20 000 at T = 6: a guard of 10 is reached.
  const SamplerOptions options{SamplerKind::uniform, ProposalKind::member, 10, 10};
  const kernels::BatchedSampler batched(packed, p.state_bounds, options);
  const int n = lib.dimension();
  std::vector<double> x(64 * n), t(64);
  std::vector<std::uint8_t> fallback(64);
  std::vector<std::int32_t> attempts(64);
  std::string kernel_error, engine_error;
  try {
    batched.sample(6.0, 9, 0, {x, n, t, fallback, attempts});
  } catch (const EngineError& e) {
    kernel_error = e.what();
  }
  UniformTimeInformedSampler reference(lib, p.state_bounds, ProposalKind::member, 10);
  try {
    for (std::uint64_t i = 0; i < 64; ++i) reference.sample(6.0, 9, i);
  } catch (const EngineError& e) {
    engine_error = e.what();
  }
  EXPECT_NE(kernel_error.find("uniform sampler: no point of S(T) among the 10 candidates"),
            std::string::npos)
      << kernel_error;
  EXPECT_EQ(kernel_error, engine_error);
  // An empty S(T) (below what the library reaches: the fused proposals certify every pair empty)
  // still falls back, whatever the guard: there is nothing to draw.
  const kernels::BatchedSampler fused(
      packed, p.state_bounds, SamplerOptions{SamplerKind::uniform, ProposalKind::fused, 10, 1});
  const double below = 0.5 * lib.lowerBound(p.start);
  EXPECT_EQ(fused.sample(below, 9, 0, {x, n, t, fallback, attempts}), 64u);
}

}  // namespace
}  // namespace tie
