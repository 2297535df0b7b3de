// Membership of N points against a list of library ellipsoids, SIMD over points (compiled once
// per vector ISA: isa_begin.hpp). The points of a block of 2 W are transposed once into structure
// of arrays; two vectors of W points per pass share every broadcast of L^-1.
#include "isa_prelude.hpp"

#include "isa_begin.hpp"

#include "dimension_dispatch.hpp"
#include "isa_entries.hpp"
#include "simd_ellipsoid.hpp"

namespace tie::kernels::detail::TIE_ISA_NS {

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
  vd offsets_lo[NN], offsets_hi[NN];  // x - q of the lanes [0, W) and [W, 2 W)
  for (int j = 0; j < nn; ++j) {
    const vd qj = splat<W>(q[j]);
    offsets_lo[j] = load<W>(x + j * ld) - qj;
    offsets_hi[j] = load<W>(x + j * ld + W) - qj;
  }
  vd d2_lo{}, d2_hi{};
  for (int i = 0; i < nn; ++i) {
    const double* row = Li + i;  // L^-1(i, j) = Li[j * P + i]
    vd y_lo = offsets_lo[0] * row[0], y_hi = offsets_hi[0] * row[0];
    for (int j = 1; j <= i; ++j) {
      const double l = row[std::size_t(j) * P];
      y_lo = madd(offsets_lo[j], l, y_lo);
      y_hi = madd(offsets_hi[j], l, y_hi);
    }
    d2_lo = madd(y_lo, y_lo, d2_lo);
    d2_hi = madd(y_hi, y_hi, d2_hi);
  }
  const vd lo = splat<W>(thr - win), hi = splat<W>(thr + win);
  near = bits<W>((d2_lo >= lo) & (d2_lo <= hi)) | (bits<W>((d2_hi >= lo) & (d2_hi <= hi)) << W);
  return bits<W>(d2_lo <= hi) | (bits<W>(d2_hi <= hi) << W);
}

template <int N>
void membershipImpl(const PackedLibrary& lib, const StatesView& pts, std::size_t begin,
                    std::size_t end, std::span<const EllipsoidRef> ids,
                    std::span<std::uint8_t> out) {
  const int n = N > 0 ? N : lib.dimension(), P = lib.paddedDimension();
  const double thr = lib.threshold(), win = lib.exactWindow();
  const std::size_t nids = ids.size(), out_ld = pts.count();
  alignas(64) double block[64 * kLanes];  // the block, component j of lane l at [j * kLanes + l]
  constexpr std::size_t ld = kLanes;
  for (std::size_t i0 = begin; i0 < end; i0 += kLanes) {
    const std::size_t lanes = std::min<std::size_t>(kLanes, end - i0);
    // Structure of arrays for the passes; lanes past the end are zeros.
    for (std::size_t l = 0; l < std::size_t(kLanes); ++l) {
      const double* p = l < lanes ? pts.state(i0 + l) : nullptr;
      for (int j = 0; j < n; ++j) block[j * ld + l] = p ? p[j] : 0.0;
    }
    for (std::size_t e = 0; e < nids; ++e) {
      const EllipsoidRef& r = ids[e];
      const PackedSets& sets = r.forward ? lib.forward() : lib.backward();
      unsigned near = 0;
      unsigned in = passOne<N>(block, ld, sets.centerOf(r.k, P),
                               sets.invCholOf(r.k, r.member, n, P), n, P, thr, win, near);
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
#if TIE_HAVE_AVX512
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
  withDimension(lib,
                [&](auto dim) { membershipImpl<dim.value>(lib, points, begin, end, ids, out); });
}

}  // namespace tie::kernels::detail::TIE_ISA_NS

#include "isa_end.hpp"
