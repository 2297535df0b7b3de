#include "tie/kernels/batched_inclusion.hpp"

#include "batch_checks.hpp"
#include "kernel_table.hpp"

namespace tie::kernels {

namespace {
void check(const PackedLibrary& lib, const StatesView& states, std::span<const double> cost_to_come,
           std::span<std::uint8_t> keep) {
  detail::checkDimension("BatchedInclusion", states, lib);
  detail::checkEntries("BatchedInclusion", "cost_to_come", cost_to_come.size(), states.count(),
                       "one per state");
  detail::checkEntries("BatchedInclusion", "keep", keep.size(), states.count(), "one per state");
}
}  // namespace

void BatchedInclusion::include(const StatesView& states, std::span<const double> cost_to_come,
                               double T, std::span<std::uint8_t> keep) const {
  check(*lib_, states, cost_to_come, keep);
  detail::activeKernels().inclusion(*lib_, states, cost_to_come, T, 0, states.count(), keep);
}

void BatchedInclusion::includeParallel(const StatesView& states,
                                       std::span<const double> cost_to_come, double T,
                                       std::span<std::uint8_t> keep, tbb::task_arena* arena) const {
  check(*lib_, states, cost_to_come, keep);
  detail::InclusionRange* const inclusion = detail::activeKernels().inclusion;
  forEachBlock(states.count(), arena, [&](std::size_t begin, std::size_t end) {
    inclusion(*lib_, states, cost_to_come, T, begin, end, keep);
  });
}

}  // namespace tie::kernels
