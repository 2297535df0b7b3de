// For a fixed seed the batched kernels' output is bit-identical with 1 and 2 threads and for any
// batch size that is a multiple of the block size (a batch is the concatenation of its parts), with
// every vector ISA the CPU supports (tie/bench/isa_sweep.hpp).
#include <gtest/gtest.h>

#include <cstring>
#include <span>
#include <string>

#include "tie/bench/isa_sweep.hpp"
#include "tie/bench/workload.hpp"
#include "tie/engine/problem_file.hpp"
#include "tie/engine/reach_library.hpp"
#include "tie/kernels/batched_inclusion.hpp"
#include "tie/kernels/batched_sampler.hpp"

namespace tie {
namespace {

struct Samples {
  std::vector<double> x, t;
  std::vector<std::uint8_t> fb;
  std::vector<std::int32_t> att;
  explicit Samples(std::size_t count, int n) : x(count * n), t(count), fb(count), att(count) {}
  kernels::SampleOutputView view(std::size_t offset, std::size_t count, int n) {
    return {std::span(x).subspan(offset * n, count * n), n, std::span(t).subspan(offset, count),
            std::span(fb).subspan(offset, count), std::span(att).subspan(offset, count)};
  }
  bool operator==(const Samples& o) const {
    return std::memcmp(x.data(), o.x.data(), x.size() * sizeof(double)) == 0 &&
           std::memcmp(t.data(), o.t.data(), t.size() * sizeof(double)) == 0 && fb == o.fb &&
           att == o.att;
  }
};

class KernelDeterminism : public ::testing::TestWithParam<std::tuple<std::string, std::string>> {
 protected:
  bench::ForcedIsa isa_{std::get<1>(GetParam())};
};

TEST_P(KernelDeterminism, SameBitsForAnyThreadCountAndBatchSize) {
  const ProblemFile f = loadProblemFile(std::string(TIE_SOURCE_DIR) + "/problems/" +
                                        std::get<0>(GetParam()) + ".yaml");
  const Problem& p = f.problem;
  const ReachLibrary lib = ReachLibrary::build(p, ReachOptions::fromParams(f.config.tie));
  const kernels::PackedLibrary packed(lib);
  const int n = lib.dimension();
  const double T = 1.5 * lib.lowerBound(p.start);
  tbb::task_arena one(1), two(2);
  const std::size_t count = 64 * 96;

  const kernels::BatchedSampler sampler(packed, p.state_bounds, f.config.tie.n_s);
  Samples serial(count, n), par1(count, n), par2(count, n), pieces(count, n);
  const std::uint64_t seed = 2024, first = 77;
  const std::size_t fb = sampler.sample(T, seed, first, serial.view(0, count, n));
  EXPECT_EQ(sampler.sampleParallel(T, seed, first, par1.view(0, count, n), &one), fb);
  EXPECT_EQ(sampler.sampleParallel(T, seed, first, par2.view(0, count, n), &two), fb);
  for (std::size_t off = 0, size = 64; off < count; off += size, size = std::min(size * 2, count)) {
    const std::size_t m = std::min(size, count - off);
    sampler.sampleParallel(T, seed, first + off, pieces.view(off, m, n), &two);
  }
  EXPECT_TRUE(serial == par1);
  EXPECT_TRUE(serial == par2);
  EXPECT_TRUE(serial == pieces);

  const kernels::BatchedInclusion inclusion(packed);
  const bench::VertexWorkload w = bench::makeVertexWorkload(lib, p.state_bounds, T, count, 5);
  const kernels::StatesView states(w.states, n, count);
  std::vector<std::uint8_t> k0(count), k1(count), k2(count), k3(count);
  inclusion.include(states, w.cost_to_come, T, k0);
  inclusion.includeParallel(states, w.cost_to_come, T, k1, &one);
  inclusion.includeParallel(states, w.cost_to_come, T, k2, &two);
  for (std::size_t off = 0; off < count; off += 640) {
    const std::size_t m = std::min<std::size_t>(640, count - off);
    inclusion.includeParallel({std::span(w.states).subspan(off * n, m * n), n, m},
                              std::span(w.cost_to_come).subspan(off, m), T,
                              std::span(k3).subspan(off, m), &two);
  }
  EXPECT_EQ(k0, k1);
  EXPECT_EQ(k0, k2);
  EXPECT_EQ(k0, k3);
}

INSTANTIATE_TEST_SUITE_P(Problems, KernelDeterminism,
                         ::testing::Combine(::testing::Values("toy2d", "eightd", "moonlander",
                                                              "quadrotor"),
                                            ::testing::ValuesIn(bench::sweepIsas())),
                         bench::ProblemIsaName());

}  // namespace
}  // namespace tie
