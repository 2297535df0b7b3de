#pragma once
// Batched Algorithm 2 (sound tau grid), same verdicts as tie::VertexInclusion(library).include:
// vertex i (state i of the view, cost-to-come t[i]) is kept iff t <= T and it lies in
// backward(k) for some k = 0 .. ceil((T - t)/delta); a range past the library keeps the vertex.
// Per vertex, horizons are scanned in chunks of W grid points (structure of arrays over k) with the
// cheapest tests first: the distance to W centres at once (inner ball: accept; bounding ball of the
// tightest member or the intersection's bounding box: reject), then member 0's full test for the
// W horizons at once, then the remaining members of the survivors (early exit on the first miss,
// exact re-check near a boundary). The verdict is an OR over k, so chunks go from the last horizon
// down, and the scan stops at the first set that contains the state.
#include <cstddef>
#include <cstdint>
#include <span>

#include "tie/kernels/batch.hpp"
#include "tie/kernels/packed_library.hpp"
#include "tie/kernels/parallel.hpp"

namespace tie::kernels {

class BatchedInclusion {
 public:
  explicit BatchedInclusion(const PackedLibrary& library) : lib_(&library) {}

  // keep[i] = 1 (keep) or 0 for state i of `states`. Throws std::invalid_argument unless the
  // states have the library's dimension and cost_to_come and keep one entry per state.
  void include(const StatesView& states, std::span<const double> cost_to_come, double T,
               std::span<std::uint8_t> keep) const;
  void includeParallel(const StatesView& states, std::span<const double> cost_to_come, double T,
                       std::span<std::uint8_t> keep, tbb::task_arena* arena = nullptr) const;

  const PackedLibrary& library() const { return *lib_; }

 private:
  const PackedLibrary* lib_;
};

}  // namespace tie::kernels
