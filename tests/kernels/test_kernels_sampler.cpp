// Batched Alg. 1 returns exactly TimeInformedSampler::sample(T, seed, i): the same x (bit for bit),
// t, fallback flag and attempt number, for every shipped problem, at a bound where most samples
// succeed and one where many fall back; also in odd dimensions (random problems), where the
// Box-Muller spare straddles attempts. The prefilter's approximations are checked against libm.
// Every test runs once per vector ISA the CPU supports (tie/bench/isa_sweep.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <string>

#include "../../kernels/src/kernel_table.hpp"
#include "sanitizer_build.hpp"
#include "test_support.hpp"
#include "tie/bench/isa_sweep.hpp"
#include "tie/engine/time_informed_sampler.hpp"
#include "tie/kernels/batched_sampler.hpp"

namespace tie {
namespace {

const std::vector<std::string> kProblems = {"toy2d", "eightd", "moonlander", "quadrotor",
                                            "quadrotor_free"};

bool sameBits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

void expectIdentical(const ReachLibrary& lib, const Box& bounds, int n_s, double T,
                     std::size_t full_count, std::uint64_t seed, const std::string& what) {
  const std::size_t count = tie_test::oracleCount(full_count);
  const kernels::PackedLibrary packed(lib);
  const kernels::BatchedSampler batched(packed, bounds, n_s);
  TimeInformedSampler oracle(lib, bounds, n_s);
  const int n = lib.dimension();
  std::vector<double> x(count * n), t(count);
  std::vector<std::uint8_t> fb(count);
  std::vector<std::int32_t> att(count);
  const std::uint64_t first = 1000;
  const std::size_t fallbacks = batched.sample(T, seed, first, {x, n, t, fb, att});
  std::size_t bad = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const InformedSample s = oracle.sample(T, seed, first + i);
    bool same = sameBits(s.t, t[i]) && s.fallback == bool(fb[i]) && s.attempts == att[i];
    for (int d = 0; d < n && same; ++d) same = sameBits(s.x[d], x[i * n + d]);
    if (!same && ++bad <= 3) {
      ADD_FAILURE() << what << ": sample " << i << " differs (fallback " << s.fallback << " vs "
                    << int(fb[i]) << ", attempts " << s.attempts << " vs " << att[i] << ")";
      for (int d = 0; d < n; ++d) std::printf("  %a %a\n", s.x[d], x[i * n + d]);
    }
  }
  EXPECT_EQ(bad, 0u) << what;
  EXPECT_EQ(fallbacks, oracle.fallbacks()) << what;
  std::cout << "[ sampler ] " << what << " T = " << T << ": " << count
            << " samples, fallback ratio " << double(fallbacks) / double(count) << "\n";
}

class KernelSampler : public ::testing::TestWithParam<std::tuple<std::string, std::string>> {
 protected:
  bench::ForcedIsa isa_{std::get<1>(GetParam())};
};

TEST_P(KernelSampler, IdenticalToTimeInformedSampler) {
  const Problem p = test::shippedProblem(std::get<0>(GetParam()));
  const PlanConfig config = test::shippedConfig(std::get<0>(GetParam()));
  const ReachLibrary lib = ReachLibrary::build(p, ReachOptions::fromParams(config.tie));
  const double lower = lib.lowerBound(p.start);
  ASSERT_GT(lower, 0.0);
  expectIdentical(lib, p.state_bounds, config.tie.n_s, 1.5 * lower, 60000, 7, p.name);
  expectIdentical(lib, p.state_bounds, config.tie.n_s, 1.02 * lower, 20000, 8,
                  p.name + " (tight T)");
  expectIdentical(lib, p.state_bounds, 3, 0.5 * lower, 5000, 9, p.name + " (below the bound)");
}

INSTANTIATE_TEST_SUITE_P(Problems, KernelSampler,
                         ::testing::Combine(::testing::ValuesIn(kProblems),
                                            ::testing::ValuesIn(bench::sweepIsas())),
                         bench::ProblemIsaName());

class KernelSamplerIsa : public ::testing::TestWithParam<std::string> {
 protected:
  bench::ForcedIsa isa_{GetParam()};
};

TEST_P(KernelSamplerIsa, IdenticalInOddAndOtherDimensions) {
  const int tested = test::forOddDimensionLibraries(
      4, [](const Problem& p, const ReachLibrary& lib, double lower, std::uint64_t seed) {
        const std::string what = p.name + " n=" + std::to_string(p.dimension());
        expectIdentical(lib, p.state_bounds, 6, 1.5 * lower, 6000, seed, what);
        expectIdentical(lib, p.state_bounds, 6, 1.05 * lower, 3000, seed, what + " (tight T)");
      });
  EXPECT_GE(tested, 3);
}

TEST_P(KernelSamplerIsa, ApproximationsAreAccurate) {
  RandomStream rng(5, 5);
  const std::size_t count = 200000;
  std::vector<double> u1(count), u2(count), c(count), s(count), w(count), r(count);
  for (std::size_t i = 0; i < count; ++i) {
    u1[i] = i < 4 ? std::ldexp(1.0, -53 + int(i)) : rng.uniformOpenZero();
    u2[i] = i < 8 ? i / 8.0 : rng.uniform();
    w[i] = i < 2 ? double(i) * 0x1.0p-53 : rng.uniform();
  }
  u1[4] = 1.0;
  kernels::detail::activeKernels().approx_box_muller(u1.data(), u2.data(), c.data(), s.data(),
                                                     count);
  double worst = 0.0;
  for (std::size_t i = 0; i < count; ++i) {
    const double rho = std::sqrt(-2.0 * std::log(u1[i]));
    const double angle = 2.0 * std::numbers::pi * u2[i];
    const double scale = std::max(rho, 1e-300);
    worst = std::max(worst, std::abs(c[i] - rho * std::cos(angle)) / scale);
    worst = std::max(worst, std::abs(s[i] - rho * std::sin(angle)) / scale);
  }
  EXPECT_LT(worst, 1e-13) << "Box-Muller approximation";
  for (int n : {1, 2, 3, 6, 8, 17, 64}) {
    kernels::detail::activeKernels().approx_root(w.data(), 1.0 / n, r.data(), count);
    double err = 0.0;
    for (std::size_t i = 0; i < count; ++i) {
      err = std::max(err, std::abs(r[i] - std::pow(w[i], 1.0 / n)));
    }
    EXPECT_LT(err, 1e-13) << "w^(1/" << n << ")";
  }
}

INSTANTIATE_TEST_SUITE_P(Isas, KernelSamplerIsa, ::testing::ValuesIn(bench::sweepIsas()),
                         bench::IsaName());

}  // namespace
}  // namespace tie
