// Batched Alg. 1: a sample's set-up before its first attempt (sampler_slot.hpp) and the test that
// finds the grid pairs whose attempts all fail. Apart from the drivers because both call it, once
// per sample; compiled once per vector ISA (isa_begin.hpp).
#include "isa_prelude.hpp"

#include "isa_begin.hpp"

#include "philox_streams.hpp"
#include "sampler_slot.hpp"

namespace tie::kernels::detail::TIE_ISA_NS {

namespace {

// h(l) - l.q = ||L^T l|| for the ellipsoid q + L (unit ball); also returns l.q.
inline double supportRadius(const double* q, const double* L, int n, int P, const double* l,
                            double& lq) {
  lq = 0.0;
  for (int i = 0; i < n; ++i) lq += l[i] * q[i];
  double s2 = 0.0;
  for (int j = 0; j < n; ++j) {
    double c = 0.0;
    for (int i = j; i < n; ++i) c += L[std::size_t(j) * P + i] * l[i];  // L lower triangular
    s2 += c * c;
  }
  return std::sqrt(s2);
}

// The margins of the member tests at an approximate point xa with |xa - x| <= dx that passed the
// bounding ball of set k (radius r): every member's d2 at xa is within tau of sqrt(d2) at x, with
// tau = ||L^-1||_F (dx + kRound |xa - q|) + 1e-12 (the rounding of a length-n dot product), and
// |xa - q| <= r. So d2(xa) > lim means d2(x) > 1 + slack + window (certainly outside), and
// d2(xa) < in_lim means d2(x) < 1 + slack - window (certainly inside).
void memberLimits(const Sampler& s, const PackedSets& sets, int k, double dx, double r, double& lim,
                  double& in_lim) {
  const double tau = sets.max_inv_chol_fro[std::size_t(k)] * (dx + kRound * r) + 1e-12;
  lim = (s.sqrt_thr_win + tau) * (s.sqrt_thr_win + tau);
  const double in_root = s.sqrt_thr_mwin - tau;
  in_lim = in_root > 0.0 ? in_root * in_root : -1.0;
}

}  // namespace

// True if no attempt of a sample with grid pair (kf, kb) can succeed: the sampled member S
// (least volume among both sets) is, with a wide margin, outside the state bounds in some
// coordinate or separated by a hyperplane from some member E of the other set. The directions
// tried are q_E - q_S, Q_E^-1 (q_E - q_S) and Q_S^-1 (q_E - q_S). Sound for the engine's
// arithmetic: S and E are inflated by 1e-8 (relative), far above the membership slack (1e-9)
// and the rounding of q + L z and of these sums.
bool provablyDoomed(const Sampler& s, int kf, int kb) {
  const PackedLibrary& lib = s.lib;
  const int n = s.n, P = s.P;
  const bool from_forward = lib.forward().log_det[kf] <= lib.backward().log_det[kb];
  const PackedSets& src = from_forward ? lib.forward() : lib.backward();
  const PackedSets& oth = from_forward ? lib.backward() : lib.forward();
  const int ks = from_forward ? kf : kb, ko = from_forward ? kb : kf;
  const int skip = src.smallest[ks];
  const double* qs = src.centerOf(ks, P);
  const double* Ls = src.cholOf(ks, n, P);
  constexpr double kInflate = 1.0 + 1e-8;
  for (int i = 0; i < n; ++i) {  // bounding box of S against the state bounds
    double r2 = 0.0;
    for (int j = 0; j <= i; ++j) r2 += Ls[std::size_t(j) * P + i] * Ls[std::size_t(j) * P + i];
    const double r = std::sqrt(r2) * kInflate + 1e-10 * (1.0 + std::abs(qs[i]));
    if (qs[i] + r < s.lo[i] || qs[i] - r > s.hi[i]) return true;
  }
  const double* qo = oth.centerOf(ko, P);
  double dq[64], l[64], y[64];
  double scale = 1.0 + src.center_abs_max[ks] + oth.center_abs_max[ko] + src.chol_fro[ks];
  for (int i = 0; i < n; ++i) dq[i] = qo[i] - qs[i];
  // y = Q^-1 dq = L^-T (L^-1 dq) for an ellipsoid with inverse factor Li.
  const auto solve = [&](const double* Li) {
    for (int i = 0; i < n; ++i) {
      double c = 0.0;
      for (int j = 0; j <= i; ++j) c += Li[std::size_t(j) * P + i] * dq[j];
      y[i] = c;
    }
    for (int j = 0; j < n; ++j) {
      double c = 0.0;
      for (int i = j; i < n; ++i) c += Li[std::size_t(j) * P + i] * y[i];
      l[j] = c;
    }
  };
  for (int m = 0; m < oth.members; ++m) {
    const double* Lo = oth.cholOf(ko, m, n, P);
    double lfro = 0.0;
    for (int j = 0; j < n; ++j)
      for (int i = j; i < n; ++i) lfro += Lo[std::size_t(j) * P + i] * Lo[std::size_t(j) * P + i];
    const double sc = scale + std::sqrt(lfro);
    for (int dir = 0; dir < 3; ++dir) {
      if (dir == 0) {
        for (int i = 0; i < n; ++i) l[i] = dq[i];
      } else if (dir == 1) {
        solve(oth.invCholOf(ko, m, n, P));
      } else {
        if (m > 0) break;  // the same for every member
        solve(src.invCholOf(ks, skip, n, P));
      }
      double norm2 = 0.0;
      for (int i = 0; i < n; ++i) norm2 += l[i] * l[i];
      if (!(norm2 > 0.0) || !std::isfinite(norm2)) continue;
      double lqs, lqo;
      const double hs = supportRadius(qs, Ls, n, P, l, lqs) * kInflate;
      const double ho = supportRadius(qo, Lo, n, P, l, lqo) * kInflate;
      if (lqs + hs + 1e-10 * std::sqrt(norm2) * sc < lqo - ho) return true;
    }
  }
  return false;
}

SlotStart initSlot(const Sampler& s, double T, std::size_t j, std::uint64_t word0, Slot& sl,
                   const SampleOutputView& out) {
  const PackedLibrary& lib = s.lib;
  const int last = lib.lastIndex();
  const double delta = lib.delta();
  sl.j = j;
  // TimeInformedSampler::sample: t = 0 + (T - 0) * uniform() (RandomStream::uniform(lo, hi)).
  sl.t = 0.0 + (T - 0.0) * toUniform(word0);
  sl.kf = std::clamp(nearestStep(sl.t / delta), 0, last);
  sl.kb = std::clamp(nearestStep((T - sl.t) / delta), 0, last);
  out.t()[j] = sl.t;
  double lf = 0.0, q_abs = 0.0;  // Frobenius norm of the sampled factor, max |centre_i|
  const bool fused = s.params.mode == SamplerMode::paper_fused;
  if (fused) {
    const PackedProposal& prop = paperProposal(s.params, sl.kf, sl.kb);
    if (prop.shape != PackedProposal::kEllipsoid) return kAlone;
    sl.from_forward = true;  // both sets are tested whole; "source" = forward
    sl.src_k = sl.kf;
    sl.src_skip = -1;
    sl.sampled_center = prop.q;
    sl.sampled_factor = prop.L;
    lf = prop.factor_norm;
    q_abs = prop.center_abs_max;
  } else {
    sl.from_forward = lib.forward().log_det[sl.kf] <= lib.backward().log_det[sl.kb];
    const PackedSets& src = sl.from_forward ? lib.forward() : lib.backward();
    sl.src_k = sl.from_forward ? sl.kf : sl.kb;
    sl.src_skip = src.smallest[sl.src_k];
    sl.sampled_center = src.centerOf(sl.src_k, s.P);
    sl.sampled_factor = src.cholOf(sl.src_k, s.n, s.P);
    lf = src.chol_fro[sl.src_k];
    q_abs = src.center_abs_max[sl.src_k];
  }
  sl.point_error = lf * kEpsZ + kRound * (1.0 + q_abs + lf);
  const double rf = std::sqrt(lib.forward().outer2[sl.kf]) + sl.point_error;
  const double rb = std::sqrt(lib.backward().outer2[sl.kb]) + sl.point_error;
  sl.forward_ball2 = rf * rf;
  sl.backward_ball2 = rb * rb;
  memberLimits(s, lib.forward(), sl.kf, sl.point_error, rf, sl.forward_lim, sl.forward_in_lim);
  memberLimits(s, lib.backward(), sl.kb, sl.point_error, rb, sl.backward_lim, sl.backward_in_lim);
  sl.hint_other = sl.hint_src = -1;
  if (fused) return kDraw;  // the doomed-pair test knows member proposals only
  // The bounded cache of sampler_params.hpp (DoomedCache); the slot is a multiplicative hash of the
  // key.
  const std::uint64_t key =
      std::uint64_t(sl.kf) * std::uint64_t(last + 1) + std::uint64_t(sl.kb) + 1;
  std::atomic<std::uint64_t>& entry =
      s.params.doomed.entries[(key * 0x9E3779B97F4A7C15ULL >> 40) & s.params.doomed.mask];
  const std::uint64_t known = entry.load(std::memory_order_relaxed);
  std::uint64_t state = known >> 2 == key ? known & 3u : 0;
  if (state == 0) {
    state = provablyDoomed(s, sl.kf, sl.kb) ? 1 : 2;
    entry.store(key << 2 | state, std::memory_order_relaxed);
  }
  return state == 1 && s.n_s > 0 ? kDoomed : kDraw;
}

}  // namespace tie::kernels::detail::TIE_ISA_NS

#include "isa_end.hpp"
