#pragma once
// Batched Alg. 1, one attempt of one sample after the vectorised pass 1: the margin tests of the
// approximate point against the member ellipsoids (classify), the exact attempt in the engine's
// arithmetic (exactAttempt), and the decision that combines them (decideAttempt). A file of its
// own because both drivers run exactly this per surviving sample; only how pass 1 is laid out
// differs between them. N is the compile-time dimension (2, 4, 6, 8, 10, 12) or 0 for the dynamic
// driver.
#ifndef TIE_ISA_NS
#error "sampler_attempt.hpp belongs to the ISA region: include it after isa_begin.hpp"
#endif

#include "sampler_slot.hpp"
#include "simd_ellipsoid.hpp"

namespace tie::kernels::detail::TIE_ISA_NS {

// x_approx = q + L z for the dynamic path (rows padded to P, a multiple of W); any column order,
// the result only feeds margins. (The lane path does this across samples, in groupRunLanes.)
inline void affineApprox(const double* q, const double* L, const double* z, int n, int P,
                         double* x) {
  using namespace simd;
  for (int r0 = 0; r0 < P; r0 += W) {
    vd acc = load<W>(q + r0);
    for (int j = 0; j < n; ++j) acc = madd(load<W>(L + std::size_t(j) * P + r0), z[j], acc);
    store<W>(x + r0, acc);
  }
}

// Certainly outside set k (some member's engine d2 > 1 + slack), from the approximate point xa
// (P padded rows). d receives xa - q (padded). r2: the set's bounding ball; lim, in_lim: the
// slot's margins for its members (Slot, memberLimits). `hint` is the member that rejected this
// sample's previous attempt: tested first on the dynamic path (the verdict does not depend on the
// order, only the time does). Returns kOutside, kInside (every member except skip certainly
// contains the exact point, so the exact path need not test this set) or kUnsure.
enum Verdict { kOutside, kInside, kUnsure };
template <int N>
inline Verdict classify(const Sampler& s, bool forward, int k, int skip, const double* xa,
                        double r2, double lim, double in_lim, double* d, int& hint) {
  using namespace simd;
  const PackedSets& sets = forward ? s.lib.forward() : s.lib.backward();
  const int n = N > 0 ? N : s.n;
  const int P = N > 0 ? Dims<N>::P : s.P;
  const double* q = sets.centerOf(k, P);
  double dist2 = 0.0;
  if constexpr (N > 0) {
    constexpr int RW = Dims<N>::RW, C = Dims<N>::C;
    using V = typename Vec<RW>::d;
    V acc{};
    for (int c = 0; c < C; ++c) {
      const V dv = load<RW>(xa + c * RW) - load<RW>(q + c * RW);
      store<RW>(d + c * RW, dv);
      acc = madd<RW>(dv, dv, acc);
    }
    dist2 = hsum<RW>(acc);
  } else {
    for (int j = 0; j < n; ++j) {
      d[j] = xa[j] - q[j];
      dist2 += d[j] * d[j];
    }
  }
  if (dist2 > r2) return kOutside;  // outside the tightest member's bounding ball
  bool inside = true;
  if constexpr (N > 0) {
    // Four members at a time, their verdicts as lane masks; stops at the first four that hold an
    // outside verdict.
    for (int m0 = 0; m0 < sets.members; m0 += 4) {
      const int c = std::min(4, sets.members - m0);
      Vec<4>::d v;
      invCholNorm2Four<N>(sets.invCholOf(k, m0, n, P), c, d, v);
      unsigned tested = (1u << c) - 1u;
      if (skip >= m0 && skip < m0 + 4) tested &= ~(1u << (skip - m0));
      if (const unsigned out = bits<4>(v > lim) & tested) {
        hint = m0 + __builtin_ctz(out);
        return kOutside;
      }
      inside = inside && (bits<4>(v < in_lim) & tested) == tested;
    }
    return inside ? kInside : kUnsure;
  }
  if (hint >= 0 && hint != skip) {
    const double v = invCholNorm2<N>(sets.invCholOf(k, hint, n, P), d, n, P);
    if (v > lim) return kOutside;
    inside = v < in_lim;
  }
  for (int m = 0; m < sets.members; ++m) {
    if (m == skip || m == hint) continue;
    const double v = invCholNorm2<N>(sets.invCholOf(k, m, n, P), d, n, P);
    if (v > lim) {
      hint = m;
      return kOutside;
    }
    inside = inside && v < in_lim;
  }
  return inside ? kInside : kUnsure;
}

// The exact attempt a of slot s (engine arithmetic), in lane `lane` of the group's draws
// (u_radial, u_angle: pair pp at [pp * kGroup + lane]; w: the radius's uniform). Returns 1
// accepted, 0 rejected, -1 when the normal vector is exactly zero (RandomStream would redraw: the
// caller asks the oracle).
template <int N>
inline int exactAttempt(const Sampler& s, Slot& slot, int a, int lane, const double* u_radial,
                        const double* u_angle, double w, double* x, double* scratch, bool check_src,
                        bool check_other) {
  const int n = N > 0 ? N : s.n;
  const int P = N > 0 ? Dims<N>::P : s.P;
  double g[64];
  // This lane's pairs, and their normals (rho cos, rho sin) in the engine's arithmetic.
  double lane_radial[kMaxPairs], lane_angle[kMaxPairs], normal_cos[kMaxPairs],
      normal_sin[kMaxPairs];
  const int pair0 = (a * n) / 2, npairs = (a * n + n - 1) / 2 - pair0 + 1;
  for (int pp = 0; pp < npairs; ++pp) {
    lane_radial[pp] = u_radial[pp * kGroup + lane];
    lane_angle[pp] = u_angle[pp * kGroup + lane];
  }
  exactPairs(lane_radial, lane_angle, npairs, normal_cos, normal_sin);  // RandomStream::normal
  for (int i = 0; i < n; ++i) {
    const int gi = a * n + i;
    const int pi = gi / 2 - pair0;
    g[i] = gi % 2 == 0 ? normal_cos[pi] : normal_sin[pi];
  }
  const double norm2 = eigenSquaredNorm(g, n);  // sampleUnitBall
  if (norm2 == 0.0) return -1;
  const double scale = scaleToBall(w, s.inv_n, norm2);
  for (int i = 0; i < n; ++i) g[i] *= scale;
  exactAffine(slot.sampled_center, slot.sampled_factor, n, P, g, x);
  for (int i = 0; i < n; ++i) {
    if (!(x[i] >= s.lo[i] && x[i] <= s.hi[i])) return 0;  // Box::contains
  }
  // Sets the approximate pass proved to contain the point (with margins) need no exact test.
  if (check_src &&
      !setContains<N>(s.lib, slot.from_forward, slot.src_k, x, scratch, slot.src_skip)) {
    return 0;
  }
  const int other_k = slot.from_forward ? slot.kb : slot.kf;
  return !check_other || setContains<N>(s.lib, !slot.from_forward, other_k, x, scratch) ? 1 : 0;
}

// Pass 2 of attempt a for one sample that pass 1 did not reject. approx: xs (P values, zero
// padded) is its approximate point; otherwise only the exact path decides. u_radial, u_angle, w:
// the group's draws, as for exactAttempt. The member of the
// other set that rejected the previous attempt first, then the other set (usually the one that
// rejects), then the sampled one, then the exact attempt. Returns true when the sample is done
// (accepted, or replayed by the oracle).
template <int N>
inline bool decideAttempt(const Sampler& s, Slot& sl, int a, int lane, bool approx,
                          const double* xs, const double* u_radial, const double* u_angle, double w,
                          double T, std::uint64_t seed, std::uint64_t first,
                          const SampleOutputView& out, std::size_t& fallbacks, double* d) {
  const PackedLibrary& lib = s.lib;
  const int n = N > 0 ? N : s.n;
  const int P = N > 0 ? Dims<N>::P : s.P;
  // The other set: its centre, bounding ball and member margins.
  const PackedSets& other = sl.from_forward ? lib.backward() : lib.forward();
  const int k_other = sl.from_forward ? sl.kb : sl.kf;
  const double other_ball2 = sl.from_forward ? sl.backward_ball2 : sl.forward_ball2;
  const double other_lim = sl.from_forward ? sl.backward_lim : sl.forward_lim;
  const double other_in_lim = sl.from_forward ? sl.backward_in_lim : sl.forward_in_lim;
  if (approx && sl.hint_other >= 0) {
    // The member that rejected the previous attempt first. Its margin assumes the approximate
    // point within the set's bounding ball; outside it the set rejects the point anyway, so a
    // rejection here is right either way.
    const double* q_other = other.centerOf(k_other, P);
    for (int r = 0; r < P; ++r) d[r] = xs[r] - q_other[r];
    if (invCholNorm2<N>(other.invCholOf(k_other, sl.hint_other, n, P), d, n, P) > other_lim) {
      return false;
    }
  }
  Verdict v_other = kUnsure, v_src = kUnsure;
  if (approx) {
    v_other = classify<N>(s, !sl.from_forward, k_other, -1, xs, other_ball2, other_lim,
                          other_in_lim, d, sl.hint_other);
    if (v_other == kOutside) return false;
    v_src = classify<N>(s, sl.from_forward, sl.src_k, sl.src_skip, xs,
                        sl.from_forward ? sl.forward_ball2 : sl.backward_ball2,
                        sl.from_forward ? sl.forward_lim : sl.backward_lim,
                        sl.from_forward ? sl.forward_in_lim : sl.backward_in_lim, d, sl.hint_src);
    if (v_src == kOutside) return false;
  }
  double* xo = out.x().state(sl.j);
  const int r = exactAttempt<N>(s, sl, a, lane, u_radial, u_angle, w, xo, d, v_src != kInside,
                                v_other != kInside);
  if (r == 1) {
    out.fallback()[sl.j] = 0;
    out.attempts()[sl.j] = a + 1;
    out.setCandidates(sl.j, a + 1);
    return true;
  }
  if (r < 0) {  // a zero normal vector: RandomStream redraws; the oracle replays the sample
    oracleSample(lib.library(), s.lo, s.hi, s.n_s, s.params.mode == SamplerMode::paper_fused, T,
                 seed, first + sl.j, xo, &out.t()[sl.j], &out.fallback()[sl.j],
                 &out.attempts()[sl.j]);
    // One candidate per attempt (an ellipsoid proposal: the fused one is not empty here).
    out.setCandidates(sl.j, out.attempts()[sl.j]);
    fallbacks += out.fallback()[sl.j];
    return true;
  }
  return false;
}

}  // namespace tie::kernels::detail::TIE_ISA_NS
