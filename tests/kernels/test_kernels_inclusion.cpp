// Batched Alg. 2 gives VertexInclusion's verdicts on 10^5 realistic vertices per shipped problem
// (a quarter of them under a sanitizer: tests/support/sanitizer_build.hpp), on horizons reaching
// past the library, and for t > T. A mismatch is allowed only for a state within 1e-9 of a set
// boundary
// (|d2 - 1| < 1e-9 for a member of a tested set); the kernel hands those to the engine, so none
// is expected. Once per vector ISA the CPU supports (tie/bench/isa_sweep.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "sanitizer_build.hpp"
#include "test_support.hpp"
#include "tie/bench/isa_sweep.hpp"
#include "tie/bench/workload.hpp"
#include "tie/engine/reach_library.hpp"
#include "tie/engine/vertex_inclusion.hpp"
#include "tie/kernels/batched_inclusion.hpp"

namespace tie {
namespace {

const std::vector<std::string> kProblems = {"toy2d", "eightd", "moonlander", "quadrotor",
                                            "quadrotor_free"};

bool nearBoundary(const ReachLibrary& lib, const Eigen::VectorXd& x, double t, double T) {
  if (t > T) return false;
  const int last = std::min(lib.lastIndex(), static_cast<int>(std::ceil((T - t) / lib.delta())));
  for (int k = 0; k <= last; ++k) {
    for (const Ellipsoid& e : lib.backward(k).members()) {
      if (std::abs(e.normalizedDistance2(x) - 1.0) < 1e-9) return true;
    }
  }
  return false;
}

class KernelInclusion : public ::testing::TestWithParam<std::tuple<std::string, std::string>> {
 protected:
  bench::ForcedIsa isa_{std::get<1>(GetParam())};
};

void compare(const ReachLibrary& lib, const Problem& p, double T, std::size_t full_count,
             std::uint64_t seed, bool flip_some_beyond_T) {
  const std::size_t count = tie_test::oracleCount(full_count);
  const kernels::PackedLibrary packed(lib);
  const kernels::BatchedInclusion batched(packed);
  const VertexInclusion oracle(lib);
  bench::VertexWorkload w = bench::makeVertexWorkload(lib, p.state_bounds, T, count, seed);
  if (flip_some_beyond_T) {
    for (std::size_t i = 0; i < w.size(); i += 97) w.cost_to_come[i] = T + 1e-3 * (i % 7);
  }
  std::vector<std::uint8_t> keep(w.size());
  const int n = lib.dimension();
  batched.include({w.states, n, w.size()}, w.cost_to_come, T, keep);
  std::size_t kept = 0, mismatches = 0, tolerated = 0;
  for (std::size_t i = 0; i < w.size(); ++i) {
    const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(&w.states[i * n], n);
    const bool expected = oracle.include(x, w.cost_to_come[i], T);
    kept += expected;
    if (expected != bool(keep[i])) {
      if (nearBoundary(lib, x, w.cost_to_come[i], T)) {
        ++tolerated;
      } else {
        ++mismatches;
        if (mismatches < 5)
          ADD_FAILURE() << p.name << ": vertex " << i << " t = " << w.cost_to_come[i];
      }
    }
  }
  EXPECT_EQ(mismatches, 0u) << p.name << " T = " << T;
  EXPECT_EQ(tolerated, 0u) << p.name << ": boundary states decided differently (allowed)";
  const double fraction = double(kept) / double(w.size());
  std::cout << "[ inclusion ] " << p.name << " T = " << T << ": " << w.size() << " vertices, "
            << 100.0 * fraction << "% kept, " << tolerated << " boundary mismatches\n";
}

TEST_P(KernelInclusion, SameVerdictsAsVertexInclusion) {
  const Problem p = test::shippedProblem(std::get<0>(GetParam()));
  const ReachLibrary lib = test::shippedLibrary(std::get<0>(GetParam()));
  const double lower = lib.lowerBound(p.start);
  ASSERT_GT(lower, 0.0);
  // A realistic bound (the benchmarks' T) and one whose horizons reach past the library.
  compare(lib, p, 1.5 * lower, 100000, 11, true);
  compare(lib, p, lib.horizon() + 2.0, 20000, 12, false);
}

// The inner test of batched Alg. 2 (PackedSets::first_inner2): a state whose member-0 distance
// is at the bound is in every member of the set by the engine's arithmetic. Checked at the bound
// itself, along each member's worst direction (the top right singular vector of L_m^-1 L_0, where
// the shrunk member 0 touches member m) and along random ones, for every backward set of every
// shipped problem; and the bound is not vacuous (it is positive on most sets).
TEST(KernelInclusionInnerTest, StatesAtTheBoundAreInEveryMember) {
  for (const std::string& name : kProblems) {
    const ReachLibrary lib = test::shippedLibrary(name);
    const kernels::PackedLibrary packed(lib);
    const kernels::PackedSets& S = packed.backward();
    std::mt19937_64 rng(5);
    std::normal_distribution<double> normal;
    int positive = 0;
    for (int k = 0; k <= lib.lastIndex(); ++k) {
      const double bound = S.first_inner2[std::size_t(k)];
      if (!(bound > 0.0)) continue;
      ++positive;
      const ReachSet& set = lib.backward(k);
      const Ellipsoid& first = set.members()[0];
      std::vector<Eigen::VectorXd> directions;
      for (const Ellipsoid& e : set.members()) {
        const Eigen::MatrixXd T = e.invChol().triangularView<Eigen::Lower>() * first.chol();
        directions.push_back(
            Eigen::JacobiSVD<Eigen::MatrixXd>(T, Eigen::ComputeFullV).matrixV().col(0));
      }
      for (int r = 0; r < 20; ++r) {
        Eigen::VectorXd z(lib.dimension());
        for (Eigen::Index i = 0; i < z.size(); ++i) z[i] = normal(rng);
        directions.push_back(z);
      }
      for (const Eigen::VectorXd& z : directions) {
        for (const double sign : {1.0, -1.0}) {
          const Eigen::VectorXd x =
              first.center() + first.chol() * (sign * std::sqrt(bound) / z.norm() * z);
          ASSERT_TRUE(set.contains(x))
              << name << " k = " << k << ": a state at the bound (member-0 d2 "
              << first.normalizedDistance2(x) << ") is outside the set";
        }
      }
    }
    EXPECT_GT(positive, (lib.lastIndex() + 1) / 2) << name << ": the inner bound is mostly vacuous";
  }
}

INSTANTIATE_TEST_SUITE_P(Problems, KernelInclusion,
                         ::testing::Combine(::testing::ValuesIn(kProblems),
                                            ::testing::ValuesIn(bench::sweepIsas())),
                         bench::ProblemIsaName());

}  // namespace
}  // namespace tie
