#include "tie/kernels/membership.hpp"

#include "batch_checks.hpp"
#include "kernel_table.hpp"

namespace tie::kernels {

namespace {
void check(const PackedLibrary& lib, const StatesView& points, std::span<const EllipsoidRef> ids,
           std::span<std::uint8_t> out) {
  detail::checkDimension("MembershipKernel", points, lib);
  detail::checkEntries("MembershipKernel", "out", out.size(), ids.size() * points.count(),
                       "one per ellipsoid and point");
}
}  // namespace

void MembershipKernel::contains(const StatesView& points, std::span<const EllipsoidRef> ids,
                                std::span<std::uint8_t> out) const {
  check(*lib_, points, ids, out);
  detail::activeKernels().membership(*lib_, points, 0, points.count(), ids, out);
}

void MembershipKernel::containsParallel(const StatesView& points, std::span<const EllipsoidRef> ids,
                                        std::span<std::uint8_t> out, tbb::task_arena* arena) const {
  check(*lib_, points, ids, out);
  detail::MembershipRange* const membership = detail::activeKernels().membership;
  forEachBlock(points.count(), arena, [&](std::size_t begin, std::size_t end) {
    membership(*lib_, points, begin, end, ids, out);
  });
}

}  // namespace tie::kernels
