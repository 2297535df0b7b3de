// Membership of N points against a list of library ellipsoids, SIMD over points (Eigen-free; may
// be compiled for AVX-512). The points of a block of 2 W are transposed once into structure of
// arrays; two vectors of W points per pass share every broadcast of L^-1.
#include <cmath>

#include "simd_ellipsoid.hpp"

namespace tie::kernels::detail {

namespace {

using namespace simd;

constexpr int kLanes = 2 * W;  // points per pass

// One pass over kLanes points (component d of lane l at x[d * ld + l]) against ellipsoid e.
// Returns the membership bits; `near` gets the lanes that the engine must decide.
template <int N>
inline unsigned passOne(const double* x, std::size_t ld, const double* q, const double* Li, int n,
                        int P, double thr, double win, unsigned& near) {
  constexpr int NN = N > 0 ? N : 64;
  const int nn = N > 0 ? N : n;
  vd d0[NN], d1[NN];
  for (int j = 0; j < nn; ++j) {
    const vd qj = splat<W>(q[j]);
    d0[j] = load<W>(x + j * ld) - qj;
    d1[j] = load<W>(x + j * ld + W) - qj;
  }
  vd s0{}, s1{};
  for (int i = 0; i < nn; ++i) {
    const double* row = Li + i;  // L^-1(i, j) = Li[j * P + i]
    vd y0 = d0[0] * row[0], y1 = d1[0] * row[0];
    for (int j = 1; j <= i; ++j) {
      const double l = row[std::size_t(j) * P];
      y0 = madd(d0[j], l, y0);
      y1 = madd(d1[j], l, y1);
    }
    s0 = madd(y0, y0, s0);
    s1 = madd(y1, y1, s1);
  }
  const vd lo = splat<W>(thr - win), hi = splat<W>(thr + win);
  near = bits<W>((s0 >= lo) & (s0 <= hi)) | (bits<W>((s1 >= lo) & (s1 <= hi)) << W);
  return bits<W>(s0 <= hi) | (bits<W>(s1 <= hi) << W);
}

template <int N>
void membershipImpl(const PackedLibrary& lib, const StatesView& pts, std::size_t begin,
                    std::size_t end, std::span<const EllipsoidRef> ids,
                    std::span<std::uint8_t> out) {
  const int n = N > 0 ? N : lib.dimension(), P = lib.paddedDimension();
  const double thr = lib.threshold(), win = lib.exactWindow();
  const std::size_t nids = ids.size(), out_ld = pts.count();
  alignas(64) double x[64 * kLanes];  // the block, component j of lane l at x[j * kLanes + l]
  constexpr std::size_t ld = kLanes;
  for (std::size_t i0 = begin; i0 < end; i0 += kLanes) {
    const std::size_t lanes = std::min<std::size_t>(kLanes, end - i0);
    // Structure of arrays for the passes; lanes past the end are zeros.
    for (std::size_t l = 0; l < std::size_t(kLanes); ++l) {
      const double* p = l < lanes ? pts.state(i0 + l) : nullptr;
      for (int j = 0; j < n; ++j) x[j * ld + l] = p ? p[j] : 0.0;
    }
    for (std::size_t e = 0; e < nids; ++e) {
      const EllipsoidRef& r = ids[e];
      const PackedSets& S = r.forward ? lib.forward() : lib.backward();
      unsigned near = 0;
      unsigned in = passOne<N>(x, ld, S.centerOf(r.k, P), S.invCholOf(r.k, r.member, n, P), n, P,
                               thr, win, near);
      near &= (lanes >= 32 ? ~0u : (1u << lanes) - 1u);
      while (near) {  // rare: the engine decides
        const int l = __builtin_ctz(near);
        near &= near - 1;
        if (engineContains(lib.library(), r.forward, r.k, r.member, pts.state(i0 + l))) {
          in |= 1u << l;
        } else {
          in &= ~(1u << l);
        }
      }
      std::uint8_t* o = out.data() + e * out_ld + i0;
#if TIE_KERNELS_SIMD && defined(__AVX512BW__) && defined(__AVX512VL__)
      if (lanes == 16) {
        _mm_storeu_si128(reinterpret_cast<__m128i*>(o), _mm_maskz_set1_epi8(__mmask16(in), 1));
        continue;
      }
#endif
      for (std::size_t l = 0; l < lanes; ++l) o[l] = (in >> l) & 1u;
    }
  }
}

}  // namespace

void membershipRange(const PackedLibrary& lib, const StatesView& points, std::size_t begin,
                     std::size_t end, std::span<const EllipsoidRef> ids,
                     std::span<std::uint8_t> out) {
  switch (dispatchedDimension(lib)) {
    case 2:
      return membershipImpl<2>(lib, points, begin, end, ids, out);
    case 4:
      return membershipImpl<4>(lib, points, begin, end, ids, out);
    case 6:
      return membershipImpl<6>(lib, points, begin, end, ids, out);
    case 8:
      return membershipImpl<8>(lib, points, begin, end, ids, out);
    case 10:
      return membershipImpl<10>(lib, points, begin, end, ids, out);
    case 12:
      return membershipImpl<12>(lib, points, begin, end, ids, out);
    default:
      return membershipImpl<0>(lib, points, begin, end, ids, out);
  }
}

}  // namespace tie::kernels::detail
