#include "tie/kernels/batched_inclusion.hpp"

#include <stdexcept>

#include "detail.hpp"

namespace tie::kernels {

namespace {
void check(const PackedLibrary& lib, std::span<const double> states,
           std::span<const double> cost_to_come, std::span<std::uint8_t> keep) {
  if (states.size() != cost_to_come.size() * std::size_t(lib.dimension()) ||
      keep.size() < cost_to_come.size()) {
    throw std::invalid_argument("BatchedInclusion: batch sizes do not match");
  }
}
}  // namespace

void BatchedInclusion::include(std::span<const double> states, std::span<const double> cost_to_come,
                               double T, std::span<std::uint8_t> keep) const {
  check(*lib_, states, cost_to_come, keep);
  detail::inclusionRange(*lib_, states.data(), cost_to_come.data(), T, 0, cost_to_come.size(),
                         keep.data());
}

void BatchedInclusion::includeParallel(std::span<const double> states,
                                       std::span<const double> cost_to_come, double T,
                                       std::span<std::uint8_t> keep, tbb::task_arena* arena) const {
  check(*lib_, states, cost_to_come, keep);
  forEachBlock(cost_to_come.size(), arena, [&](std::size_t begin, std::size_t end) {
    detail::inclusionRange(*lib_, states.data(), cost_to_come.data(), T, begin, end, keep.data());
  });
}

}  // namespace tie::kernels
