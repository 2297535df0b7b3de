#pragma once
// The uniform sampler's first-pair rule: is x in F ∩ B of some pair before p (in t order)?
// Exactly UniformPairTable::coveredBefore (the bounds are not tested), with x tested against W
// pairs at once, structure of arrays over the pairs (ProposalTable's coverage arrays), from
// p - 1 down (the nearest pairs overlap the most, so a covered point is usually found at once):
// the distance to W forward and W backward centres (inside both inner balls: covered; outside
// either tightest bounding ball or either intersection's bounding box: not this pair), then
// member 0 of both sets for the W pairs (full precision), then the remaining members of the
// survivors (early exit on the first miss, the engine deciding near a boundary). The verdict is
// an OR over the pairs, so the order changes the time, never the answer; the scan stops at the
// first covering pair.
#ifndef TIE_ISA_NS
#error "sampler_coverage.hpp belongs to the ISA region: include it after isa_begin.hpp"
#endif

#include "simd_ellipsoid.hpp"

namespace tie::kernels::detail::TIE_ISA_NS {

template <int N>
bool coveredBefore(const PackedLibrary& lib, const ProposalTable& tab, const double* x, int p,
                   double* d) {
  using namespace simd;
  if (p <= 0) return false;
  const int n = N > 0 ? N : lib.dimension();
  const std::size_t Qp = std::size_t(tab.padded_pairs);
  const double thr_hi = lib.threshold() + lib.exactWindow();
  const double thr_lo = lib.threshold() - lib.exactWindow();
  int hint_f = -1, hint_b = -1;
  for (int q0 = (p - 1) / W * W; q0 >= 0; q0 -= W) {
    vd df[64], db[64];
    vd f2{}, b2{};
    vi inbox = vi{} - 1;
    for (int j = 0; j < n; ++j) {
      const vd xj = splat<W>(x[j]);
      df[j] = xj - load<W>(tab.f_center.data() + j * Qp + q0);
      db[j] = xj - load<W>(tab.b_center.data() + j * Qp + q0);
      f2 = madd(df[j], df[j], f2);
      b2 = madd(db[j], db[j], b2);
      const vd af = (vd)((vi)df[j] & 0x7fffffffffffffffLL);
      const vd ab = (vd)((vi)db[j] & 0x7fffffffffffffffLL);
      inbox &= (af <= load<W>(tab.f_half.data() + j * Qp + q0)) &
               (ab <= load<W>(tab.b_half.data() + j * Qp + q0));
    }
    const int lanes = std::min(W, p - q0);
    const unsigned valid = lanes >= 32 ? ~0u : (1u << lanes) - 1u;
    const vi inner =
        (f2 <= load<W>(tab.f_inner2.data() + q0)) & (b2 <= load<W>(tab.b_inner2.data() + q0));
    if (bits<W>(inner) & valid) return true;
    unsigned cand = bits<W>((f2 <= load<W>(tab.f_outer2.data() + q0)) &
                            (b2 <= load<W>(tab.b_outer2.data() + q0)) & inbox) &
                    valid;
    if (!cand) continue;
    // Member 0 of both sets for the W pairs at once.
    vd sf{}, sb{};
    for (int i = 0, t = 0; i < n; ++i) {
      vd yf{}, yb{};
      for (int j = 0; j <= i; ++j, ++t) {
        yf = madd(load<W>(tab.f_first.data() + t * Qp + q0), df[j], yf);
        yb = madd(load<W>(tab.b_first.data() + t * Qp + q0), db[j], yb);
      }
      sf = madd(yf, yf, sf);
      sb = madd(yb, yb, sb);
    }
    cand &= ~(bits<W>(sf > thr_hi) | bits<W>(sb > thr_hi));
    const unsigned near_f = bits<W>(sf >= thr_lo), near_b = bits<W>(sb >= thr_lo);
    while (cand) {  // nearest pair first
      const int l = 31 - __builtin_clz(cand);
      cand &= ~(1u << l);
      const PackedProposal& pair = tab.pairs[std::size_t(q0 + l)];
      if (setContains<N>(lib, true, pair.kf, x, d, (near_f >> l) & 1u ? -1 : 0, &hint_f) &&
          setContains<N>(lib, false, pair.kb, x, d, (near_b >> l) & 1u ? -1 : 0, &hint_b)) {
        return true;
      }
    }
  }
  return false;
}

}  // namespace tie::kernels::detail::TIE_ISA_NS
