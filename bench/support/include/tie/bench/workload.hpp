#pragma once
// Realistic inputs for the kernels' oracle tests and the benchmarks (tie_bench_support; not part
// of the installed libraries).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace tie {
class ReachLibrary;
struct Box;
}  // namespace tie

namespace tie::bench {

// Candidate vertices (row-major states, cost-to-come) for Alg. 2 at cost bound T: t uniform over
// [0, T]; states mixed: 40% uniform in the forward set F(t) (the sets tree vertices with cost t lie
// in), 30% uniform in a backward set B_k, k uniform over the tested horizons (mostly inside),
// 25% uniform over the state bounds (mostly outside), 5% within 1e-12 (relative) of the boundary of
// a backward member ellipsoid (the rounding-sensitive case).
struct VertexWorkload {
  int dimension = 0;
  double T = 0.0;
  std::vector<double> states;
  std::vector<double> cost_to_come;
  std::size_t size() const { return cost_to_come.size(); }
};
VertexWorkload makeVertexWorkload(const ReachLibrary& library, const Box& bounds, double T,
                                  std::size_t count, std::uint64_t seed);

}  // namespace tie::bench
