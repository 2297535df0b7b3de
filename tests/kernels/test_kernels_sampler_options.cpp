// The batched samplers for every SamplerOptions return exactly the scalar references' samples:
// paper + fused is TimeInformedSampler(lib, bounds, n_s, ProposalKind::fused).sample(T, seed, i),
// uniform (with either proposal) is UniformTimeInformedSampler(lib, bounds, proposal,
// max_candidates).sample(T, seed, i): the same x (bit for bit), t, fallback flag, attempt number
// and candidate count, for every shipped problem at several T (most samples succeed / a tight T /
// below the library's bound, where S(T) may be empty), in odd dimensions (random problems: the
// dynamic path, Box-Muller's spare carried across candidates), with 1 and 2 threads and for
// split batches; double integrators of n = 6 .. 12 on the compile-time and the dynamic path. Every
// test runs once per vector ISA the CPU supports (tie/bench/isa_sweep.hpp).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <functional>
#include <memory>
#include <string>

#include "../../kernels/src/fixed_dimensions.hpp"
#include "sanitizer_build.hpp"
#include "test_support.hpp"
#include "tie/bench/chain_problem.hpp"
#include "tie/bench/isa_sweep.hpp"
#include "tie/engine/sampler_options.hpp"
#include "tie/engine/time_informed_sampler.hpp"
#include "tie/engine/uniform_time_informed_sampler.hpp"
#include "tie/kernels/batched_sampler.hpp"

namespace tie {
namespace {

const std::vector<std::string> kProblems = {"toy2d", "eightd", "moonlander", "quadrotor",
                                            "quadrotor_free"};

bool sameBits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

struct Batch {
  std::vector<double> x, t;
  std::vector<std::uint8_t> fb;
  std::vector<std::int32_t> att, cand;
  Batch(std::size_t count, int n) : x(count * n), t(count), fb(count), att(count), cand(count) {}
  kernels::SampleOutputView view(int n) { return {x, n, t, fb, att, cand}; }
  bool operator==(const Batch& o) const {
    return std::memcmp(x.data(), o.x.data(), x.size() * sizeof(double)) == 0 &&
           std::memcmp(t.data(), o.t.data(), t.size() * sizeof(double)) == 0 && fb == o.fb &&
           att == o.att && cand == o.cand;
  }
};

// The scalar reference of `options`.
std::function<InformedSample(double, std::uint64_t, std::uint64_t)> reference(
    const ReachLibrary& lib, const Box& bounds, const SamplerOptions& options) {
  if (options.sampler == SamplerKind::paper) {
    auto s = std::make_shared<TimeInformedSampler>(lib, bounds, options.n_s, options.proposal);
    return [s](double T, std::uint64_t seed, std::uint64_t i) { return s->sample(T, seed, i); };
  }
  auto s = std::make_shared<UniformTimeInformedSampler>(lib, bounds, options.proposal,
                                                        options.max_candidates);
  return [s](double T, std::uint64_t seed, std::uint64_t i) { return s->sample(T, seed, i); };
}

std::string label(const SamplerOptions& o) {
  return toString(o.sampler) + "-" + toString(o.proposal);
}

void expectIdentical(const ReachLibrary& lib, const Box& bounds, const SamplerOptions& options,
                     double T, std::size_t full_count, std::uint64_t seed,
                     const std::string& what) {
  const std::size_t count = tie_test::oracleCount(full_count);
  const kernels::PackedLibrary packed(lib);
  const kernels::BatchedSampler batched(packed, bounds, options);
  const auto oracle = reference(lib, bounds, options);
  const int n = lib.dimension();
  Batch b(count, n);
  const std::uint64_t first = 500;
  tbb::task_arena two(2);
  const std::size_t fallbacks = batched.sampleParallel(T, seed, first, b.view(n), &two);
  std::size_t bad = 0, oracle_fallbacks = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const InformedSample s = oracle(T, seed, first + i);
    oracle_fallbacks += s.fallback;
    bool same = sameBits(s.t, b.t[i]) && s.fallback == bool(b.fb[i]) && s.attempts == b.att[i] &&
                s.candidates == b.cand[i];
    for (int d = 0; d < n && same; ++d) same = sameBits(s.x[d], b.x[i * n + d]);
    if (!same && ++bad <= 3) {
      ADD_FAILURE() << what << ": sample " << i << " differs (t " << s.t << " vs " << b.t[i]
                    << ", fallback " << s.fallback << " vs " << int(b.fb[i]) << ", attempts "
                    << s.attempts << " vs " << b.att[i] << ", candidates " << s.candidates << " vs "
                    << b.cand[i] << ")";
      for (int d = 0; d < n; ++d) std::printf("  %a %a\n", s.x[d], b.x[i * n + d]);
    }
  }
  EXPECT_EQ(bad, 0u) << what;
  EXPECT_EQ(fallbacks, oracle_fallbacks) << what;
  // The calling thread alone gives the same bits.
  Batch serial(count, n);
  EXPECT_EQ(batched.sample(T, seed, first, serial.view(n)), fallbacks) << what;
  EXPECT_TRUE(serial == b) << what << ": 1 thread differs from 2";
  // A batch split in two gives the same bits (sample i depends on (T, seed, i) only).
  Batch split(count, n);
  const std::size_t half = count / 2;
  const auto part = [&](std::size_t begin, std::size_t size) {
    return kernels::SampleOutputView{std::span(split.x).subspan(begin * n, size * n),
                                     n,
                                     std::span(split.t).subspan(begin, size),
                                     std::span(split.fb).subspan(begin, size),
                                     std::span(split.att).subspan(begin, size),
                                     std::span(split.cand).subspan(begin, size)};
  };
  batched.sampleParallel(T, seed, first + half, part(half, count - half), &two);
  batched.sample(T, seed, first, part(0, half));
  EXPECT_TRUE(split == b) << what << ": a split batch differs";
  std::cout << "[ sampler ] " << what << " " << label(options) << " T = " << T << ": " << count
            << " samples, fallback ratio " << double(fallbacks) / double(count) << "\n";
}

const SamplerOptions kPaperMember{SamplerKind::paper, ProposalKind::member, 10, 100000};
const SamplerOptions kPaperFused{SamplerKind::paper, ProposalKind::fused, 10, 100000};
const SamplerOptions kUniformFused{SamplerKind::uniform, ProposalKind::fused, 10, 100000};
const SamplerOptions kUniformMember{SamplerKind::uniform, ProposalKind::member, 10, 100000};

class KernelSamplerOptions : public ::testing::TestWithParam<std::tuple<std::string, std::string>> {
 protected:
  bench::ForcedIsa isa_{std::get<1>(GetParam())};
};

TEST_P(KernelSamplerOptions, PaperFusedIdenticalToTimeInformedSampler) {
  const Problem p = test::shippedProblem(std::get<0>(GetParam()));
  const PlanConfig config = test::shippedConfig(std::get<0>(GetParam()));
  const ReachLibrary lib = ReachLibrary::build(p, ReachOptions::fromParams(config.tie));
  const double lower = lib.lowerBound(p.start);
  ASSERT_GT(lower, 0.0);
  SamplerOptions o = kPaperFused;
  o.n_s = config.tie.n_s;
  expectIdentical(lib, p.state_bounds, o, 1.5 * lower, 20000, 7, p.name);
  expectIdentical(lib, p.state_bounds, o, 1.02 * lower, 6000, 8, p.name + " (tight T)");
  o.n_s = 3;
  expectIdentical(lib, p.state_bounds, o, 0.5 * lower, 3000, 9, p.name + " (below the bound)");
}

TEST_P(KernelSamplerOptions, UniformIdenticalToUniformTimeInformedSampler) {
  const Problem p = test::shippedProblem(std::get<0>(GetParam()));
  const PlanConfig config = test::shippedConfig(std::get<0>(GetParam()));
  const ReachLibrary lib = ReachLibrary::build(p, ReachOptions::fromParams(config.tie));
  const double lower = lib.lowerBound(p.start);
  ASSERT_GT(lower, 0.0);
  expectIdentical(lib, p.state_bounds, kUniformFused, 1.5 * lower, 3000, 7, p.name);
  expectIdentical(lib, p.state_bounds, kUniformFused, 1.05 * lower, 1000, 8, p.name + " (tight T)");
  expectIdentical(lib, p.state_bounds, kUniformMember, 1.5 * lower, 1000, 10, p.name + " (member)");
  SamplerOptions guard = kUniformFused;
  guard.max_candidates = 3;  // the guard's fallbacks
  expectIdentical(lib, p.state_bounds, guard, 0.5 * lower, 500, 9, p.name + " (below the bound)");
}

// At a loose T (3.3 times the lower bound) fused proposals used to differ in the last bit between
// the reference and the kernels' table, fused at different heap addresses: with 16-byte aligned
// blocks Eigen vectorised (with FMA) only the 32/64-byte aligned part of small products. The
// engine is now compiled with EIGEN_UNALIGNED_VECTORIZE=0 (engine/CMakeLists.txt); this pins it.
TEST_P(KernelSamplerOptions, FusedIdenticalAtLooseT) {
  const Problem p = test::shippedProblem(std::get<0>(GetParam()));
  const PlanConfig config = test::shippedConfig(std::get<0>(GetParam()));
  const ReachLibrary lib = ReachLibrary::build(p, ReachOptions::fromParams(config.tie));
  const double lower = lib.lowerBound(p.start);
  SamplerOptions o = kPaperFused;
  o.n_s = config.tie.n_s;
  expectIdentical(lib, p.state_bounds, o, 3.3 * lower, 3000, 3, p.name + " (loose T)");
  expectIdentical(lib, p.state_bounds, kUniformFused, 3.3 * lower, 1000, 3, p.name + " (loose T)");
}

INSTANTIATE_TEST_SUITE_P(Problems, KernelSamplerOptions,
                         ::testing::Combine(::testing::ValuesIn(kProblems),
                                            ::testing::ValuesIn(bench::sweepIsas())),
                         bench::ProblemIsaName());

class KernelSamplerOptionsIsa : public ::testing::TestWithParam<std::string> {
 protected:
  bench::ForcedIsa isa_{GetParam()};
};

TEST_P(KernelSamplerOptionsIsa, IdenticalInOddAndOtherDimensions) {
  const int tested = test::forOddDimensionLibraries(
      4, [](const Problem& p, const ReachLibrary& lib, double lower, std::uint64_t seed) {
        const std::string what = p.name + " n=" + std::to_string(p.dimension());
        SamplerOptions o = kPaperFused;
        o.n_s = 6;
        expectIdentical(lib, p.state_bounds, o, 1.5 * lower, 3000, seed, what);
        expectIdentical(lib, p.state_bounds, kUniformFused, 1.5 * lower, 600, seed, what);
        expectIdentical(lib, p.state_bounds, kUniformMember, 1.2 * lower, 300, seed, what);
      });
  EXPECT_GE(tested, 3);
}

// The compile-time sizes (n = 6, 8, 10, 12) and the dynamic path, which serves them too when the
// fixed sizes are switched off (detail::useFixedDimensions, as tie_bench does to measure them):
// every sampler gives the reference's bits on both, on double integrators of these dimensions.
TEST_P(KernelSamplerOptionsIsa, IdenticalInCompileTimeAndDynamicPaths) {
  struct FixedDimensionsRestored {
    ~FixedDimensionsRestored() { kernels::detail::useFixedDimensions(true); }
  } restore;
  for (const int n : {6, 8, 10, 12}) {
    const Problem p = bench::chainOfIntegrators(n);
    const ReachLibrary lib = ReachLibrary::build(p, bench::chainReachOptions());
    const double lower = lib.lowerBound(p.start);
    ASSERT_GT(lower, 0.0) << p.name;
    for (const bool fixed : {true, false}) {
      kernels::detail::useFixedDimensions(fixed);
      const std::string what = p.name + (fixed ? " (compile-time n)" : " (dynamic n)");
      expectIdentical(lib, p.state_bounds, kPaperMember, 1.5 * lower, 3000, 11, what);
      expectIdentical(lib, p.state_bounds, kPaperFused, 1.5 * lower, 2000, 12, what);
      expectIdentical(lib, p.state_bounds, kUniformFused, 1.5 * lower, 600, 13, what);
      expectIdentical(lib, p.state_bounds, kUniformMember, 1.5 * lower, 300, 14, what);
    }
  }
}

TEST(KernelSamplerOptions, RefusesNegativeBudgets) {
  const Problem p = test::shippedProblem("toy2d");
  const PlanConfig config = test::shippedConfig("toy2d");
  const ReachLibrary lib = ReachLibrary::build(p, ReachOptions::fromParams(config.tie));
  const kernels::PackedLibrary packed(lib);
  SamplerOptions o = kUniformFused;
  o.max_candidates = -1;
  try {
    kernels::BatchedSampler(packed, p.state_bounds, o);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "BatchedSampler: max_candidates -1 (expected >= 0)");
  }
}

INSTANTIATE_TEST_SUITE_P(Isas, KernelSamplerOptionsIsa, ::testing::ValuesIn(bench::sweepIsas()),
                         bench::IsaName());

}  // namespace
}  // namespace tie
