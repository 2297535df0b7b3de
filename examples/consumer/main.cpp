// A program outside tie's source tree, built against an installed tie (find_package(tie)).
// It builds a reachability library from matrices (no problem file), draws a batch of Alg. 1
// samples with the batched sampler, decides two batches of candidate vertices with the batched
// Alg. 2, and checks every answer against tie's scalar engine. Exit status 0 iff all checks hold.
#include <Eigen/Dense>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "tie/engine/linear_system.hpp"
#include "tie/engine/problem.hpp"
#include "tie/engine/random_stream.hpp"
#include "tie/engine/reach_library.hpp"
#include "tie/engine/time_informed_sampler.hpp"
#include "tie/engine/vertex_inclusion.hpp"
#include "tie/kernels/batched_inclusion.hpp"
#include "tie/kernels/batched_sampler.hpp"
#include "tie/kernels/packed_library.hpp"

namespace {

int failures = 0;

void check(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "tie_consumer: FAILED: %s\n", what);
    ++failures;
  }
}

}  // namespace

int main() {
  // Double integrator p'' = u, |u| <= 1: from rest at p = 0 to rest at p = 4 takes 4 s at best
  // (bang-bang), so for a best cost T = 5 the time-informed set is a real, bounded subset.
  tie::LinearSystem system;
  system.A = (Eigen::MatrixXd(2, 2) << 0.0, 1.0, 0.0, 0.0).finished();
  system.B = (Eigen::MatrixXd(2, 1) << 0.0, 1.0).finished();
  system.c = Eigen::VectorXd::Zero(2);
  system.controls = tie::ControlSet::makeBox(Eigen::VectorXd::Constant(1, -1.0),
                                             Eigen::VectorXd::Constant(1, 1.0));
  const Eigen::VectorXd start = Eigen::Vector2d(0.0, 0.0);
  tie::GoalRegion goal;
  goal.center = Eigen::Vector2d(4.0, 0.0);
  goal.radius = 0.3;
  tie::Box bounds;
  bounds.lower = Eigen::Vector2d(-2.0, -3.0);
  bounds.upper = Eigen::Vector2d(6.0, 3.0);

  tie::ReachOptions options;
  options.delta = 0.1;
  options.horizon = 8.0;
  const tie::ReachLibrary library = tie::ReachLibrary::build(system, start, goal, options);
  std::printf("library: dimension %d, grid points 0..%d, %zu ellipsoids per set\n",
              library.dimension(), library.lastIndex(), library.forward(0).members().size());
  check(library.lastIndex() == 80, "the grid has horizon / delta = 80 intervals");
  check(library.forward(0).contains(start), "F(0) contains the start");
  check(library.backward(0).contains(goal.center), "B(0) contains the goal centre");

  // Batched Alg. 1: caller-owned output, one stream per sample (seed, index).
  const double T = 5.0;
  const int n_s = 10;
  const std::uint64_t seed = 7;
  const std::size_t count = 4096;
  const int n = library.dimension();
  const tie::kernels::PackedLibrary packed(library);
  const tie::kernels::BatchedSampler sampler(packed, bounds, n_s);
  std::vector<double> x(count * n), t(count);
  std::vector<std::uint8_t> fallback(count);
  std::vector<std::int32_t> attempts(count);
  const std::size_t fallbacks = sampler.sampleParallel(T, seed, 0, {x, n, t, fallback, attempts});

  // Every sample is the scalar engine's sample of the same index, bit for bit, and every
  // non-fallback sample lies in F(t) and B(T - t) at the grid points it was drawn for. (The
  // engine allocates each InformedSample::x and this program frees it: that is where a heap
  // allocator compiled differently on the two sides would show.)
  tie::TimeInformedSampler scalar(library, bounds, n_s);
  std::size_t identical = 0, inside = 0, drawn = 0;
  for (std::size_t j = 0; j < count; ++j) {
    const Eigen::Map<const Eigen::VectorXd> xj(x.data() + j * n, n);
    const tie::InformedSample ref = scalar.sample(T, seed, j);
    if (ref.x == xj && ref.t == t[j] && ref.fallback == (fallback[j] != 0)) ++identical;
    if (fallback[j]) continue;
    ++drawn;
    if (library.forward(library.nearestIndex(t[j])).contains(xj) &&
        library.backward(library.nearestIndex(T - t[j])).contains(xj) && bounds.contains(xj)) {
      ++inside;
    }
  }
  std::printf(
      "sampler: %zu samples for T = %g, %zu fallbacks (%.1f%%), %zu identical to the "
      "scalar engine, %zu of %zu drawn samples inside F(t) and B(T - t)\n",
      count, T, fallbacks, 100.0 * double(fallbacks) / double(count), identical, inside, drawn);
  check(fallbacks == scalar.fallbacks(), "as many fallbacks as the scalar engine");
  check(identical == count, "every batched sample equals the scalar sample of its index");
  check(inside == drawn, "every drawn sample is in F(t), B(T - t) and the state bounds");
  check(drawn > count / 2, "most samples are drawn from the sets, not by the fallback");

  // Batched Alg. 2, batch 1: the drawn samples as vertices with cost-to-come t. Each lies in
  // B(T - t) at the nearest grid point, inside the horizons Alg. 2 tests, so all must be kept.
  const tie::kernels::BatchedInclusion inclusion(packed);
  const tie::VertexInclusion scalar_inclusion(library);
  std::vector<double> states, cost_to_come;
  for (std::size_t j = 0; j < count; ++j) {
    if (fallback[j]) continue;
    states.insert(states.end(), x.begin() + j * n, x.begin() + (j + 1) * n);
    cost_to_come.push_back(t[j]);
  }
  std::vector<std::uint8_t> keep(cost_to_come.size());
  inclusion.include({states, n, cost_to_come.size()}, cost_to_come, T, keep);
  std::size_t kept = 0;
  for (std::uint8_t k : keep) kept += k;
  std::printf("inclusion of the samples at their own t: %zu of %zu kept\n", kept, keep.size());
  check(kept == keep.size(), "every sample of F(t) ∩ B(T - t) is kept at cost-to-come t");

  // Batch 2: uniform states of the bounds with uniform cost-to-come; the verdicts are the scalar
  // engine's, and the test discriminates (some kept, some rejected).
  const std::size_t m = 4096;
  states.resize(m * n);
  cost_to_come.resize(m);
  tie::RandomStream rng(seed, 1u << 30);
  for (std::size_t i = 0; i < m; ++i) {
    for (int d = 0; d < n; ++d) states[i * n + d] = rng.uniform(bounds.lower[d], bounds.upper[d]);
    cost_to_come[i] = rng.uniform(0.0, T);
  }
  keep.assign(m, 0);
  inclusion.includeParallel({states, n, m}, cost_to_come, T, keep);
  std::size_t agree = 0;
  kept = 0;
  for (std::size_t i = 0; i < m; ++i) {
    const Eigen::Map<const Eigen::VectorXd> v(states.data() + i * n, n);
    kept += keep[i];
    agree += (keep[i] != 0) == scalar_inclusion.include(v, cost_to_come[i], T);
  }
  std::printf(
      "inclusion of %zu uniform vertices: %zu kept (%.1f%%), %zu verdicts equal to the "
      "scalar engine\n",
      m, kept, 100.0 * double(kept) / double(m), agree);
  check(agree == m, "every batched verdict equals the scalar Alg. 2");
  check(kept > 0 && kept < m, "the uniform batch is partly kept, partly rejected");

  if (failures) {
    std::fprintf(stderr, "tie_consumer: %d check(s) failed\n", failures);
    return 1;
  }
  std::printf("tie_consumer: all checks passed\n");
  return 0;
}
