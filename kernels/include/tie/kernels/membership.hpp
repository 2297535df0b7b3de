#pragma once
// Membership of N points against any list of library ellipsoids: out[e * out_ld + i] = 1 iff
// point i is in ellipsoid ids[e], exactly Ellipsoid::contains (d2 <= 1 + kMembershipSlack; the
// engine re-decides the rare points whose d2 lies within PackedLibrary::exactWindow() of the
// threshold). SIMD over points: the points come as structure of arrays.
#include <cstddef>
#include <cstdint>
#include <span>

#include "tie/kernels/packed_library.hpp"
#include "tie/kernels/parallel.hpp"

namespace tie::kernels {

struct EllipsoidRef {
  bool forward = false;  // forward(k) or backward(k) of the library
  int k = 0;
  int member = 0;
};

// Component d of point i is data[d * ld + i], i < count, ld >= count.
struct SoaPoints {
  const double* data = nullptr;
  std::size_t count = 0;
  std::size_t ld = 0;
};

class MembershipKernel {
 public:
  explicit MembershipKernel(const PackedLibrary& library) : lib_(&library) {}

  void contains(const SoaPoints& points, std::span<const EllipsoidRef> ids, std::uint8_t* out,
                std::size_t out_ld) const;
  void containsParallel(const SoaPoints& points, std::span<const EllipsoidRef> ids,
                        std::uint8_t* out, std::size_t out_ld,
                        tbb::task_arena* arena = nullptr) const;

  // Floating-point operations of one point-ellipsoid test as this kernel does it: n subtractions,
  // the triangular product L^-1 d (row i: one multiply and i fused multiply-adds, i.e. 2i + 1),
  // and the squared norm (n multiply-adds): n + n^2 + 2n.
  static double flopsPerTest(int n) { return double(n) * n + 3.0 * n; }

 private:
  const PackedLibrary* lib_;
};

}  // namespace tie::kernels
