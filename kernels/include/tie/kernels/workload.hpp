#pragma once
// Realistic inputs for the oracle tests and the benchmarks (not used by the kernels themselves).
#include <cstdint>
#include <vector>

namespace tie {
class ReachLibrary;
struct Box;
}  // namespace tie

namespace tie::kernels {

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

// The library's lower bound on the cost from the start x_s to the goal: delta * min{k : x_s in
// backward(k)} (the smallest T for which Alg. 2 keeps the start itself); -1 if none.
double libraryLowerBound(const ReachLibrary& library, const std::vector<double>& start);

// Structure-of-arrays copy (n x count) of row-major states.
std::vector<double> toSoa(const std::vector<double>& states, int n);

}  // namespace tie::kernels
