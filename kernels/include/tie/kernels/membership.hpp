#pragma once
// Membership of N points against any list of library ellipsoids: out[e * N + i] = 1 iff point i
// is in ellipsoid ids[e], exactly Ellipsoid::contains (d2 <= 1 + kMembershipSlack; the engine
// re-decides the rare points whose d2 lies within PackedLibrary::exactWindow() of the threshold).
// SIMD over points: each block of 2 W points is transposed once into structure of arrays and
// tested against every ellipsoid.
#include <cstddef>
#include <cstdint>
#include <span>

#include "tie/kernels/batch.hpp"
#include "tie/kernels/ellipsoid_ref.hpp"
#include "tie/kernels/packed_library.hpp"
#include "tie/kernels/parallel.hpp"

namespace tie::kernels {

class MembershipKernel {
 public:
  explicit MembershipKernel(const PackedLibrary& library) : lib_(&library) {}

  // Throws std::invalid_argument unless the points have the library's dimension and out has
  // ids.size() * points.count() entries.
  void contains(const StatesView& points, std::span<const EllipsoidRef> ids,
                std::span<std::uint8_t> out) const;
  void containsParallel(const StatesView& points, std::span<const EllipsoidRef> ids,
                        std::span<std::uint8_t> out, tbb::task_arena* arena = nullptr) const;

  // Floating-point operations of one point-ellipsoid test as this kernel does it: n subtractions,
  // the triangular product L^-1 d (row i: one multiply and i fused multiply-adds, i.e. 2i + 1),
  // and the squared norm (n multiply-adds): n + n^2 + 2n.
  static double flopsPerTest(int n) { return double(n) * n + 3.0 * n; }

 private:
  const PackedLibrary* lib_;
};

}  // namespace tie::kernels
