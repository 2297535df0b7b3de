// docs/api.md promises that the batched kernels can sit in a planner's inner loop: the caller owns
// every output buffer and a call makes no heap allocation of its own. This binary counts every
// malloc-family call (operator new and Eigen's allocations included) while the kernels run, on
// the shipped problems and on an odd-dimensional one, serially and on two threads.
#include <gtest/gtest.h>

#include <atomic>
#include <cerrno>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <span>
#include <string>
#include <vector>

#include "sanitizer_build.hpp"
#include "test_support.hpp"
#include "tie/bench/isa_sweep.hpp"
#include "tie/bench/workload.hpp"
#include "tie/engine/reach_library.hpp"
#include "tie/kernels/batched_inclusion.hpp"
#include "tie/kernels/batched_sampler.hpp"

// Under AddressSanitizer or ThreadSanitizer the allocator belongs to the sanitizer: the counting
// replacements are not compiled and every test here is skipped (tools/ci/sanitizers.sh).
#define SKIP_IF_SANITIZED()                                                            \
  if (kSanitizedAllocator)                                                             \
  GTEST_SKIP() << "replaces malloc, which a sanitizer build's runtime owns (tools/ci/" \
                  "sanitizers.sh)"

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
[[maybe_unused]] void count() {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

#if defined(TIE_SANITIZED_ALLOCATOR)
constexpr bool kSanitizedAllocator = true;
#else
constexpr bool kSanitizedAllocator = false;

// glibc's allocator under its internal names: the replacements below count and forward, so every
// allocation of the process still comes from (and is freed by) glibc's malloc.
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
}

extern "C" {
void* malloc(std::size_t size) {
  count();
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  count();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  count();
  return __libc_realloc(p, size);
}
void* memalign(std::size_t alignment, std::size_t size) {
  count();
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  count();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** p, std::size_t alignment, std::size_t size) {
  count();
  *p = __libc_memalign(alignment, size);
  return *p ? 0 : ENOMEM;
}
}
#endif

namespace tie {
namespace {

// Allocations made by f() on any thread.
template <class F>
long allocationsOf(F&& f) {
  allocations.store(0);
  counting.store(true);
  f();
  counting.store(false);
  return allocations.load();
}

TEST(AllocationCounter, SeesAllocations) {
  SKIP_IF_SANITIZED();
  // The counter itself: a vector and an Eigen vector are two allocations.
  const long seen = allocationsOf([] {
    std::vector<double> v(100);
    Eigen::VectorXd e = Eigen::VectorXd::Zero(50);
    EXPECT_EQ(v[0] + e.sum(), 0.0);
  });
  EXPECT_EQ(seen, 2);
}

struct KernelCounts {
  long sampler = 0, inclusion = 0, boundary_inclusion = 0;
  std::size_t accepted = 0;  // samples drawn from the sets (not fallbacks)
};

// `rounds` batches of each kernel after one warm-up batch (which may create per-thread scratch).
// Alg. 2 decides the batch's samples at their own time and as many uniform states of the bounds
// with uniform cost-to-come (a planner's candidates: generic points, none within rounding distance
// of a stored boundary), then, separately, the workload's vertices placed within 1e-12 of a
// member's boundary, which the engine re-decides exactly.
KernelCounts countKernelAllocations(const Problem& p, const ReachOptions& options,
                                    tbb::task_arena* arena, int rounds) {
  const ReachLibrary lib = ReachLibrary::build(p, options);
  const kernels::PackedLibrary packed(lib);
  const kernels::BatchedSampler sampler(packed, p.state_bounds, TieParams{}.n_s);
  const kernels::BatchedInclusion inclusion(packed);
  const int n = lib.dimension();
  const double lower = lib.lowerBound(p.start);
  EXPECT_GT(lower, 0.0) << p.name;
  const double T = 1.5 * lower;
  const std::size_t B = 512;
  const bench::VertexWorkload boundary =
      bench::makeVertexWorkload(lib, p.state_bounds, T, B * (rounds + 1), 11);
  std::vector<double> x(2 * B * n), t(2 * B);  // samples first, then the uniform states
  std::vector<std::uint8_t> fallback(B), keep(2 * B);
  std::vector<std::int32_t> attempts(B);
  const kernels::SampleOutputView out{std::span(x).first(B * n), n, std::span(t).first(B), fallback,
                                      attempts};
  RandomStream rng(99, 0);

  KernelCounts run;
  auto include = [&](std::span<const double> states, std::span<const double> costs) {
    const kernels::StatesView view(states, n, costs.size());
    return allocationsOf([&] {
      if (arena) {
        inclusion.includeParallel(view, costs, T, std::span(keep.data(), costs.size()), arena);
      } else {
        inclusion.include(view, costs, T, std::span(keep.data(), costs.size()));
      }
    });
  };
  for (int r = 0; r <= rounds; ++r) {
    std::size_t fallbacks = 0;
    const long s = allocationsOf([&] {
      fallbacks = arena ? sampler.sampleParallel(T, 5, r * B, out, arena)
                        : sampler.sample(T, 5, r * B, out);
    });
    for (std::size_t i = B; i < 2 * B; ++i) {
      for (int d = 0; d < n; ++d) {
        x[i * n + d] = rng.uniform(p.state_bounds.lower[d], p.state_bounds.upper[d]);
      }
      t[i] = rng.uniform(0.0, T);
    }
    const long generic = include(x, t);
    std::size_t kept = 0;
    for (std::size_t i = 0; i < B; ++i) kept += !fallback[i] && keep[i];
    EXPECT_EQ(kept, B - fallbacks) << "a sample of F(t) ∩ B(T - t) is kept at its own t";
    const long near = include(std::span(boundary.states.data() + r * B * n, B * n),
                              std::span(boundary.cost_to_come.data() + r * B, B));
    if (r == 0) continue;  // warm-up
    run.sampler += s;
    run.inclusion += generic;
    run.boundary_inclusion += near;
    run.accepted += B - fallbacks;
  }
  return run;
}

class KernelAllocation : public ::testing::TestWithParam<std::tuple<std::string, std::string>> {
 protected:
  bench::ForcedIsa isa_{std::get<1>(GetParam())};
};

TEST_P(KernelAllocation, NoHeapAllocationPerCall) {
  SKIP_IF_SANITIZED();
  const Problem p = test::shippedProblem(std::get<0>(GetParam()));
  ASSERT_EQ(p.dimension() % 2, 0) << "the shipped problems are even-dimensional";
  tbb::task_arena two(2);
  for (tbb::task_arena* arena : {static_cast<tbb::task_arena*>(nullptr), &two}) {
    const KernelCounts run =
        countKernelAllocations(p, test::shippedReachOptions(std::get<0>(GetParam())), arena, 8);
    // At most a per-thread scratch vector created after the warm-up (a thread's first exact
    // re-check), never one per call or per sample.
    const long threads = arena ? 2 : 1;
    const char* how = arena ? ", 2 threads" : ", serial";
    EXPECT_LE(run.sampler, threads) << p.name << how;
    EXPECT_LE(run.inclusion, threads) << p.name << how;
    EXPECT_GT(run.accepted, 0u) << p.name;
    // Points within rounding distance of a boundary: the engine's exact test allocates a small
    // temporary per re-check (reported, not promised away; docs/api.md says so).
    std::printf("%s%s: %ld allocations for %d near-boundary vertex batches of 512\n",
                p.name.c_str(), how, run.boundary_inclusion, 8);
  }
}

INSTANTIATE_TEST_SUITE_P(Shipped, KernelAllocation,
                         ::testing::Combine(::testing::Values("toy2d", "moonlander", "quadrotor",
                                                              "eightd"),
                                            ::testing::ValuesIn(bench::sweepIsas())),
                         bench::ProblemIsaName());

// Odd state dimensions: the exact q + L z of an accepted attempt is the engine's Eigen expression
// (kernels/src/exact_fallback.cpp, engineAffine), one small temporary per accepted sample. The
// bound documents that cost (docs/api.md); Alg. 2 on generic points still allocates nothing.
TEST(KernelAllocationOddDimension, AtMostOnePerAcceptedSample) {
  SKIP_IF_SANITIZED();
  Problem p;
  p.name = "triple_integrator";
  p.system.A = Eigen::MatrixXd::Zero(3, 3);
  p.system.A(0, 1) = p.system.A(1, 2) = 1.0;
  p.system.B = Eigen::MatrixXd::Zero(3, 1);
  p.system.B(2, 0) = 1.0;
  p.system.c = Eigen::VectorXd::Zero(3);
  p.system.controls =
      ControlSet::makeBox(Eigen::VectorXd::Constant(1, -1.0), Eigen::VectorXd::Constant(1, 1.0));
  p.state_bounds.lower = Eigen::Vector3d(-2.0, -3.0, -3.0);
  p.state_bounds.upper = Eigen::Vector3d(6.0, 3.0, 3.0);
  p.start = Eigen::Vector3d::Zero();
  p.goal.center = Eigen::Vector3d(4.0, 0.0, 0.0);
  p.goal.radius = 0.3;
  ReachOptions options;
  options.horizon = 12.0;
  const KernelCounts run = countKernelAllocations(p, options, nullptr, 8);
  EXPECT_GT(run.accepted, 0u);
  EXPECT_LE(run.sampler, static_cast<long>(run.accepted) + 1);
  EXPECT_LE(run.inclusion, 1);
}

}  // namespace
}  // namespace tie
