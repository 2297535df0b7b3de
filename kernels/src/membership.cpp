#include "tie/kernels/membership.hpp"

#include "detail.hpp"

namespace tie::kernels {

void MembershipKernel::contains(const SoaPoints& points, std::span<const EllipsoidRef> ids,
                                std::uint8_t* out, std::size_t out_ld) const {
  detail::membershipRange(*lib_, points, 0, points.count, ids.data(), ids.size(), out, out_ld);
}

void MembershipKernel::containsParallel(const SoaPoints& points, std::span<const EllipsoidRef> ids,
                                        std::uint8_t* out, std::size_t out_ld,
                                        tbb::task_arena* arena) const {
  forEachBlock(points.count, arena, [&](std::size_t begin, std::size_t end) {
    detail::membershipRange(*lib_, points, begin, end, ids.data(), ids.size(), out, out_ld);
  });
}

}  // namespace tie::kernels
