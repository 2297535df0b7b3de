// The membership kernel answers exactly Ellipsoid::contains for every (point, ellipsoid) pair,
// including points placed within 1e-12 of the boundaries, in every shipped problem, with every
// vector ISA the CPU supports (tie/bench/isa_sweep.hpp).
#include <gtest/gtest.h>

#include <string>

#include "tie/bench/isa_sweep.hpp"
#include "tie/engine/ball_sampler.hpp"
#include "tie/engine/problem_file.hpp"
#include "tie/engine/reach_library.hpp"
#include "tie/kernels/membership.hpp"

namespace tie {
namespace {

const std::vector<std::string> kProblems = {"toy2d", "eightd", "moonlander", "quadrotor",
                                            "quadrotor_free"};

class KernelMembership : public ::testing::TestWithParam<std::tuple<std::string, std::string>> {
 protected:
  bench::ForcedIsa isa_{std::get<1>(GetParam())};
};

TEST_P(KernelMembership, SameAnswersAsEllipsoidContains) {
  const ProblemFile f = loadProblemFile(std::string(TIE_SOURCE_DIR) + "/problems/" +
                                        std::get<0>(GetParam()) + ".yaml");
  const Problem& p = f.problem;
  const ReachLibrary lib = ReachLibrary::build(p, ReachOptions::fromParams(f.config.tie));
  const kernels::PackedLibrary packed(lib);
  const kernels::MembershipKernel kernel(packed);
  const int n = lib.dimension(), M = packed.members();
  RandomStream rng(3, 0);
  std::vector<kernels::EllipsoidRef> ids;
  for (int e = 0; e < 40; ++e) {
    ids.push_back({e % 2 == 0, static_cast<int>(rng.nextU64() % (lib.lastIndex() + 1)),
                   static_cast<int>(rng.nextU64() % M)});
  }
  const std::size_t count = 2003;  // not a multiple of the vector width: exercises the tail
  std::vector<double> rows(count * n);
  for (std::size_t i = 0; i < count; ++i) {
    const auto& id = ids[i % ids.size()];
    const Ellipsoid& e = (id.forward ? lib.forward(id.k) : lib.backward(id.k)).members()[id.member];
    Eigen::VectorXd x;
    if (i % 3 == 0) {
      x = sampleBox(rng, p.state_bounds.lower, p.state_bounds.upper);
    } else {
      Eigen::VectorXd z = sampleUnitBall(rng, n);
      if (i % 3 == 2) z = z.normalized() * (1.0 + 1e-12 * (2.0 * rng.uniform() - 1.0));
      x = e.fromUnitBall(z);
    }
    for (int d = 0; d < n; ++d) rows[i * n + d] = x[d];
  }
  const kernels::StatesView points(rows, n, count);
  std::vector<std::uint8_t> out(ids.size() * count, 7);
  kernel.contains(points, ids, out);
  std::size_t bad = 0, inside = 0;
  for (std::size_t e = 0; e < ids.size(); ++e) {
    const auto& id = ids[e];
    const Ellipsoid& el =
        (id.forward ? lib.forward(id.k) : lib.backward(id.k)).members()[id.member];
    for (std::size_t i = 0; i < count; ++i) {
      const bool expected = el.contains(Eigen::Map<const Eigen::VectorXd>(&rows[i * n], n).eval());
      inside += expected;
      if (expected != bool(out[e * count + i])) ++bad;
    }
  }
  EXPECT_EQ(bad, 0u);
  EXPECT_GT(inside, 0u);
  // The parallel variant writes the same bytes.
  std::vector<std::uint8_t> par(out.size(), 9);
  tbb::task_arena two(2);
  kernel.containsParallel(points, ids, par, &two);
  EXPECT_EQ(par, out);
}

INSTANTIATE_TEST_SUITE_P(Problems, KernelMembership,
                         ::testing::Combine(::testing::ValuesIn(kProblems),
                                            ::testing::ValuesIn(bench::sweepIsas())),
                         bench::ProblemIsaName());

}  // namespace
}  // namespace tie
