// Batched Algorithm 1, the hot loop (Eigen-free; may be compiled for AVX-512).
//
// Stream layout of sample `index` (RandomStream(seed, index), position p = Philox4x64 block p / 4,
// word p % 4), with n the dimension and normals numbered g = 0, 1, ... across attempts:
//   p = 0                                   t = T * uniform
//   pair q (normals 2q, 2q + 1):            p = 1 + 2q + floor(2q / n)  (uniformOpenZero, uniform)
//   radius of attempt a (0-based):          p = 1 + 2 ceil((a + 1) n / 2) + a
//   fallback box coordinate i:              p = 1 + 2 ceil(n_s n / 2) + n_s + i
// (RandomStream::normal keeps the second value of a pair as a spare, so for odd n a pair straddles
// two attempts; the formulas cover that.) Any attempt can therefore be evaluated on its own.
#include <Random123/philox.h>

#include <atomic>
#include <cmath>
#include <numbers>

#include "simd_ellipsoid.hpp"

namespace tie::kernels::detail {

namespace {

using namespace simd;

// ---------------------------------------------------------------------------------------------
// Vectorised approximations (prefilter only; never returned). Relative errors are ~1e-15; the
// margins below assume 1e-10 on the unit-ball point, and the accuracy test checks 1e-13.

inline vd vsqrt(vd x) {
#if TIE_KERNELS_SIMD && defined(__AVX512F__)
  // maskz form: GCC 12 warns about _mm512_undefined_pd inside _mm512_sqrt_pd
  return reinterpret_cast<vd>(_mm512_maskz_sqrt_pd(__mmask8(0xff), reinterpret_cast<__m512d>(x)));
#elif TIE_KERNELS_SIMD && defined(__AVX2__)
  return reinterpret_cast<vd>(_mm256_sqrt_pd(reinterpret_cast<__m256d>(x)));
#else
  vd r;
  for (int l = 0; l < W; ++l) r[l] = std::sqrt(x[l]);
  return r;
#endif
}

// log(x) for normal x > 0 (and x = 0 gives about -709.1).
inline vd vlog(vd x) {
  const vi bits = (vi)x;
  vi e = ((bits >> 52) & 0x7ff) - 1023;
  vd m = (vd)((bits & 0x000fffffffffffffLL) | 0x3ff0000000000000LL);
  const vi big = m > 1.4142135623730951;
  m = big ? m * 0.5 : m;
  e -= big;  // big is -1 where true
  const vd f = m - 1.0;
  const vd s = f / (m + 1.0);
  const vd s2 = s * s;
  // log(m) = 2 atanh(s) = 2 s (1 + s^2/3 + s^4/5 + ...), |s| <= 0.1716
  vd p = splat<W>(1.0 / 23);
  p = p * s2 + 1.0 / 21;
  p = p * s2 + 1.0 / 19;
  p = p * s2 + 1.0 / 17;
  p = p * s2 + 1.0 / 15;
  p = p * s2 + 1.0 / 13;
  p = p * s2 + 1.0 / 11;
  p = p * s2 + 1.0 / 9;
  p = p * s2 + 1.0 / 7;
  p = p * s2 + 1.0 / 5;
  p = p * s2 + 1.0 / 3;
  p = p * s2 + 1.0;
  const vd ed = __builtin_convertvector(e, vd);
  return ed * std::numbers::ln2 + (s + s) * p;
}

// exp(y) for y in [-700, 0].
inline vd vexp(vd y) {
  y = y < -700.0 ? splat<W>(-700.0) : y;
  const vd kd = (y * std::numbers::log2e + 0x1.8p52) - 0x1.8p52;
  const vd r = (y - kd * 0x1.62e42fefa3800p-1) - kd * 0x1.ef35793c76730p-45;
  vd p = splat<W>(1.0 / 6227020800.0);         // 1/13!
  p = p * r + 1.0 / 479001600.0;               // 1/12!
  p = p * r + 1.0 / 39916800.0;
  p = p * r + 1.0 / 3628800.0;
  p = p * r + 1.0 / 362880.0;
  p = p * r + 1.0 / 40320.0;
  p = p * r + 1.0 / 5040.0;
  p = p * r + 1.0 / 720.0;
  p = p * r + 1.0 / 120.0;
  p = p * r + 1.0 / 24.0;
  p = p * r + 1.0 / 6.0;
  p = p * r + 0.5;
  p = p * r + 1.0;
  p = p * r + 1.0;
  const vi ki = __builtin_convertvector(kd, vi);
  return p * (vd)((ki + 1023) << 52);
}

// (cos, sin) of 2 pi u for u in [0, 1], reduced exactly in u.
inline void vsincos2pi(vd u, vd& c, vd& s) {
  const vd x = u * 4.0;
  const vd qd = (x + 0x1.8p52) - 0x1.8p52;
  const vd r = (x - qd) * (std::numbers::pi / 2);
  const vi q = __builtin_convertvector(qd, vi) & 3;
  const vd r2 = r * r;
  vd sp = splat<W>(-1.0 / 1307674368000.0);  // -1/15!
  sp = sp * r2 + 1.0 / 6227020800.0;
  sp = sp * r2 - 1.0 / 39916800.0;
  sp = sp * r2 + 1.0 / 362880.0;
  sp = sp * r2 - 1.0 / 5040.0;
  sp = sp * r2 + 1.0 / 120.0;
  sp = sp * r2 - 1.0 / 6.0;
  const vd sn = r + r * r2 * sp;
  vd cp = splat<W>(1.0 / 20922789888000.0);  // 1/16!
  cp = cp * r2 - 1.0 / 87178291200.0;
  cp = cp * r2 + 1.0 / 479001600.0;
  cp = cp * r2 - 1.0 / 3628800.0;
  cp = cp * r2 + 1.0 / 40320.0;
  cp = cp * r2 - 1.0 / 720.0;
  cp = cp * r2 + 1.0 / 24.0;
  cp = cp * r2 - 0.5;
  const vd cs = 1.0 + r2 * cp;
  // quadrant q: (cos, sin) = (c, s), (-s, c), (-c, -s), (s, -c) of the reduced angle
  const vi odd = (q & 1) != 0;
  const vd base_c = odd ? sn : cs, base_s = odd ? cs : sn;
  const vi neg_c = (q == 1) | (q == 2), neg_s = q >= 2;
  c = neg_c ? -base_c : base_c;
  s = neg_s ? -base_s : base_s;
}

void boxMullerArrays(const double* u1, const double* u2, double* c, double* s, std::size_t count) {
  for (std::size_t i = 0; i < count; i += W) {  // arrays are padded to a multiple of W
    const vd rho = vsqrt(-2.0 * vlog(load<W>(u1 + i)));
    vd cs, sn;
    vsincos2pi(load<W>(u2 + i), cs, sn);
    store<W>(c + i, rho * cs);
    store<W>(s + i, rho * sn);
  }
}

void rootArrays(const double* w, double inv_n, double* r, std::size_t count) {
  for (std::size_t i = 0; i < count; i += W) {
    const vd x = load<W>(w + i);
    const vd r0 = vexp(vlog(x) * inv_n);
    store<W>(r + i, x == 0.0 ? splat<W>(0.0) : r0);  // pow(0, 1/n) = 0
  }
}

// ---------------------------------------------------------------------------------------------
// Exact draws. The floating-point parts of the engine's arithmetic live in exact_math.cpp
// (compiled without FMA contraction); the two FMAs the engine's compiled code does in
// TimeInformedSampler::sample (t = 0 + (T - 0) u) and sampleBox (lo + (hi - lo) u) are explicit.

inline double toUniform(std::uint64_t u) { return static_cast<double>(u >> 11) * 0x1.0p-53; }
inline double toOpenZero(std::uint64_t u) {
  return (static_cast<double>(u >> 11) + 1.0) * 0x1.0p-53;
}

// Philox4x64-10 of counters {block, 0, 0, 0} under keys {seed, stream}, for `count` jobs at once:
// out[w * stride + j] = word w of job j (exactly r123::Philox4x64). Vectorised over jobs (vector
// extensions: the 64 x 64 -> 128-bit products from 32-bit halves).
void philoxJobs(std::uint64_t seed, const std::uint64_t* stream, const std::uint64_t* block,
                int count, std::uint64_t* out, int stride) {
  int j = 0;
#if TIE_KERNELS_SIMD
  typedef std::uint64_t vu __attribute__((vector_size(8 * W)));
  const auto mulhilo = [](vu a, std::uint64_t b, vu& hi) {
    const std::uint64_t bl = b & 0xffffffffu, bh = b >> 32;
    const vu al = a & 0xffffffffu, ah = a >> 32;
    const vu ll = al * bl, lh = al * bh, hl = ah * bl, hh = ah * bh;
    const vu mid = (ll >> 32) + (lh & 0xffffffffu) + (hl & 0xffffffffu);
    hi = hh + (lh >> 32) + (hl >> 32) + (mid >> 32);
    return a * b;
  };
  for (; j + W <= count; j += W) {
    vu c0, k1, c1{}, c2{}, c3{};
    std::memcpy(&c0, block + j, sizeof c0);
    std::memcpy(&k1, stream + j, sizeof k1);
    vu k0 = vu{} + seed;
    for (int r = 0; r < 10; ++r) {
      if (r > 0) {
        k0 += 0x9E3779B97F4A7C15ULL;
        k1 += 0xBB67AE8584CAA73BULL;
      }
      vu hi0, hi1;
      const vu lo0 = mulhilo(c0, 0xD2E7470EE14C6C93ULL, hi0);
      const vu lo1 = mulhilo(c2, 0xCA5A826395121157ULL, hi1);
      c0 = hi1 ^ c1 ^ k0;
      c1 = lo1;
      c2 = hi0 ^ c3 ^ k1;
      c3 = lo0;
    }
    std::memcpy(out + j, &c0, sizeof c0);
    std::memcpy(out + stride + j, &c1, sizeof c1);
    std::memcpy(out + 2 * stride + j, &c2, sizeof c2);
    std::memcpy(out + 3 * stride + j, &c3, sizeof c3);
  }
#endif
  for (; j < count; ++j) {
    const auto v = r123::Philox4x64{}(r123::Philox4x64::ctr_type{{block[j], 0, 0, 0}},
                                      r123::Philox4x64::key_type{{seed, stream[j]}});
    for (int w = 0; w < 4; ++w) out[w * stride + j] = v.v[w];
  }
}

struct Stream {
  r123::Philox4x64::key_type key;
  r123::Philox4x64::ctr_type v;
  std::uint64_t block = ~std::uint64_t(0);
  std::uint64_t at(std::uint64_t pos) {
    const std::uint64_t b = pos >> 2;
    if (b != block) {
      v = r123::Philox4x64{}(r123::Philox4x64::ctr_type{{b, 0, 0, 0}}, key);
      block = b;
    }
    return v.v[pos & 3];
  }
};

// ---------------------------------------------------------------------------------------------

constexpr int kGroup = 64;         // samples evaluated together, attempt by attempt
constexpr double kEpsZ = 1e-10;    // bound on ||z_approx - z|| in the unit ball
constexpr double kRound = 1e-13;   // relative rounding allowance of a length-n dot product
constexpr int kMaxPairs = 33;      // pairs one attempt touches, n <= 64

struct Slot {
  std::size_t j = 0;  // position in the output batch
  Stream stream;
  double t = 0.0;
  int kf = 0, kb = 0;
  bool from_forward = true;
  int src_k = 0, src_skip = 0;  // sampled set / its least-volume member
  double dx = 0.0;              // bound on |x_approx - x| (2-norm)
  double rF2 = 0.0, rB2 = 0.0;  // squared bounding-ball radii inflated by dx
  int pair0 = 0, lane0 = 0, npairs = 0;
  int hint_other = -1, hint_src = -1;  // members that rejected the previous attempt
};

// std::lround for x >= 0 (ReachLibrary::nearestIndex), without the libm call: x - trunc(x) is exact.
inline int nearestStep(double x) {
  const double r = std::trunc(x);
  return static_cast<int>(r) + (x - r >= 0.5 ? 1 : 0);
}

inline std::uint64_t pairPos(std::uint64_t q, int n) { return 1 + 2 * q + (2 * q) / n; }
inline std::uint64_t radiusPos(int a, int n) {
  return 1 + 2 * ((std::uint64_t(a + 1) * n + 1) / 2) + std::uint64_t(a);
}

struct Sampler {
  const PackedLibrary& lib;
  const double* lo;
  const double* hi;
  int n_s, n, P;
  double inv_n, thr, win, sqrt_thr_win, sqrt_thr_mwin;
  std::atomic<std::uint8_t>* doomed;
};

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

// x_approx = q + L z (rows padded); any column order, the result only feeds margins.
template <int N>
inline void affineApprox(const double* q, const double* L, const double* z, int n, int P,
                         double* x) {
  if constexpr (N > 0) {
    constexpr int RW = Dims<N>::RW, C = Dims<N>::C, PP = Dims<N>::P;
    using V = typename Vec<RW>::d;
    V acc[C];
    for (int c = 0; c < C; ++c) acc[c] = load<RW>(q + c * RW);
    for (int j = 0; j < N; ++j) {
      const V b = splat<RW>(z[j]);
      for (int c = 0; c < C; ++c) acc[c] += load<RW>(L + j * PP + c * RW) * b;
    }
    for (int c = 0; c < C; ++c) store<RW>(x + c * RW, acc[c]);
  } else {
    for (int r0 = 0; r0 < P; r0 += W) {
      vd acc = load<W>(q + r0);
      for (int j = 0; j < n; ++j) acc += load<W>(L + std::size_t(j) * P + r0) * splat<W>(z[j]);
      store<W>(x + r0, acc);
    }
  }
}

// Certainly outside set k (some member's engine d2 > 1 + slack), from the approximate point xa
// (P padded rows). d receives xa - q (padded). `hint` is the member that rejected this sample's
// previous attempt: tested first (the verdict does not depend on the order, only the time does).
// Returns kOutside, kInside (every member except skip certainly contains the exact point, so the
// exact path need not test this set) or kUnsure.
enum Verdict { kOutside, kInside, kUnsure };
template <int N>
inline Verdict classify(const Sampler& s, bool forward, int k, int skip, const double* xa,
                        double r2, double dx, double* d, int& hint) {
  const PackedSets& S = forward ? s.lib.forward() : s.lib.backward();
  const int n = N > 0 ? N : s.n;
  const int P = N > 0 ? Dims<N>::P : s.P;
  const double* q = S.centerOf(k, P);
  double dist2 = 0.0;
  if constexpr (N > 0) {
    constexpr int RW = Dims<N>::RW, C = Dims<N>::C;
    using V = typename Vec<RW>::d;
    V acc{};
    for (int c = 0; c < C; ++c) {
      const V dv = load<RW>(xa + c * RW) - load<RW>(q + c * RW);
      store<RW>(d + c * RW, dv);
      acc += dv * dv;
    }
    dist2 = hsum<RW>(acc);
  } else {
    for (int j = 0; j < n; ++j) {
      d[j] = xa[j] - q[j];
      dist2 += d[j] * d[j];
    }
  }
  if (dist2 > r2) return kOutside;  // outside the tightest member's bounding ball
  const double tau = S.max_inv_chol_fro[k] * (dx + kRound * std::sqrt(dist2)) + 1e-12;
  const double lim = (s.sqrt_thr_win + tau) * (s.sqrt_thr_win + tau);
  const double in_root = s.sqrt_thr_mwin - tau;
  const double in_lim = in_root > 0.0 ? in_root * in_root : -1.0;
  bool inside = true;
  if (N > 0 && S.members <= 64) {
    // All members in one interleaved pass (no early exit, but four independent FMA chains).
    double v[64];
    if constexpr (N > 0) invCholNorm2Many<N>(S.invCholOf(k, 0, n, P), S.members, d, v);
    for (int m = 0; m < S.members; ++m) {
      if (m == skip) continue;
      if (v[m] > lim) {
        hint = m;
        return kOutside;
      }
      inside = inside && v[m] < in_lim;
    }
    return inside ? kInside : kUnsure;
  }
  if (hint >= 0 && hint != skip) {
    const double v = invCholNorm2<N>(S.invCholOf(k, hint, n, P), d, n, P);
    if (v > lim) return kOutside;
    inside = v < in_lim;
  }
  for (int m = 0; m < S.members; ++m) {
    if (m == skip || m == hint) continue;
    const double v = invCholNorm2<N>(S.invCholOf(k, m, n, P), d, n, P);
    if (v > lim) {
      hint = m;
      return kOutside;
    }
    inside = inside && v < in_lim;
  }
  return inside ? kInside : kUnsure;
}

// The exact attempt a of slot s (engine arithmetic). Returns 1 accepted, 0 rejected, -1 when the
// normal vector is exactly zero (RandomStream would redraw: the caller asks the oracle).
template <int N>
int exactAttempt(const Sampler& s, Slot& slot, int a, const double* u1, const double* u2, double w,
                 double* x, double* scratch, bool check_src, bool check_other) {
  const int n = N > 0 ? N : s.n;
  const int P = N > 0 ? Dims<N>::P : s.P;
  double g[64];
  double pc[kMaxPairs], ps[kMaxPairs];
  exactPairs(u1 + slot.lane0, u2 + slot.lane0, slot.npairs, pc, ps);  // RandomStream::normal
  for (int i = 0; i < n; ++i) {
    const int gi = a * n + i;
    const int pi = gi / 2 - slot.pair0;
    g[i] = gi % 2 == 0 ? pc[pi] : ps[pi];
  }
  const double norm2 = eigenSquaredNorm(g, n);  // sampleUnitBall
  if (norm2 == 0.0) return -1;
  const double scale = scaleToBall(w, s.inv_n, norm2);
  for (int i = 0; i < n; ++i) g[i] *= scale;
  const PackedSets& src = slot.from_forward ? s.lib.forward() : s.lib.backward();
  if (n % 2 == 0) {
    exactAffineEven(src.centerOf(slot.src_k, P), src.cholOf(slot.src_k, n, P), n, P, g, x);
  } else {  // Eigen's scalar remainder row has its own order: let Eigen do it
    engineAffine(s.lib.library(), slot.from_forward, slot.src_k, g, x);
  }
  for (int i = 0; i < n; ++i) {
    if (!(x[i] >= s.lo[i] && x[i] <= s.hi[i])) return 0;  // Box::contains
  }
  // Sets the approximate pass proved to contain the point (with margins) need no exact test.
  if (check_src && !setContains<N>(s.lib, slot.from_forward, slot.src_k, x, scratch, slot.src_skip)) {
    return 0;
  }
  const int other_k = slot.from_forward ? slot.kb : slot.kf;
  return !check_other || setContains<N>(s.lib, !slot.from_forward, other_k, x, scratch) ? 1 : 0;
}

template <int N>
std::size_t groupRun(const Sampler& s, double T, std::uint64_t seed, std::uint64_t first,
                     std::size_t begin, std::size_t end, const SampleBatchView& out) {
  const int n = N > 0 ? N : s.n;
  const int P = N > 0 ? Dims<N>::P : s.P;
  const PackedLibrary& lib = s.lib;
  const int last = lib.lastIndex();
  const double delta = lib.delta();
  Slot slots[kGroup];
  int active[kGroup], doomed[kGroup];
  int ndoomed = 0;
  constexpr int kLanes = roundUp(kGroup * kMaxPairs, 8);
  alignas(64) double U1[kLanes], U2[kLanes], GC[kLanes], GS[kLanes];
  alignas(64) double WR[kGroup], RR[kGroup];
  constexpr int kMaxJobs = kGroup * (2 * kMaxPairs + 2 + 8) / 4;
  alignas(64) std::uint64_t job_stream[kMaxJobs], job_block[kMaxJobs], raw[4 * kMaxJobs];
  alignas(64) double g[64] = {}, z[64] = {}, d[64] = {};
  alignas(64) double XA[kGroup * 64];  // approximate points, P per active sample
  unsigned char status[kGroup];         // pass 1: 0 rejected, 1 go on, 2 exact only
  std::size_t fallbacks = 0;
  const int m = static_cast<int>(end - begin);
  int nactive = 0;
  // Block 0 of every stream (the draw of t), all samples at once.
  for (int i = 0; i < m; ++i) {
    job_stream[i] = first + begin + i;
    job_block[i] = 0;
  }
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"  // GCC 12: the m entries were just written
  philoxJobs(seed, job_stream, job_block, m, raw, kMaxJobs);
#pragma GCC diagnostic pop
  for (int i = 0; i < m; ++i) {
    Slot& sl = slots[i];
    sl.j = begin + i;
    sl.stream.key = r123::Philox4x64::key_type{{seed, first + sl.j}};
    sl.stream.block = ~std::uint64_t(0);
    // TimeInformedSampler::sample: t = 0 + (T - 0) * uniform() (contracted to an FMA).
    sl.t = std::fma(toUniform(raw[i]), T - 0.0, 0.0);
    sl.kf = std::clamp(nearestStep(sl.t / delta), 0, last);
    sl.kb = std::clamp(nearestStep((T - sl.t) / delta), 0, last);
    sl.from_forward = lib.forward().log_det[sl.kf] <= lib.backward().log_det[sl.kb];
    const PackedSets& src = sl.from_forward ? lib.forward() : lib.backward();
    sl.src_k = sl.from_forward ? sl.kf : sl.kb;
    sl.src_skip = src.smallest[sl.src_k];
    const double lf = src.chol_fro[sl.src_k];
    sl.dx = lf * kEpsZ + kRound * (1.0 + src.center_abs_max[sl.src_k] + lf);
    const double rf = std::sqrt(lib.forward().outer2[sl.kf]) + sl.dx;
    const double rb = std::sqrt(lib.backward().outer2[sl.kb]) + sl.dx;
    sl.rF2 = rf * rf;
    sl.rB2 = rb * rb;
    sl.hint_other = sl.hint_src = -1;
    out.t[sl.j] = sl.t;
    std::atomic<std::uint8_t>& known = s.doomed[std::size_t(sl.kf) * (last + 1) + sl.kb];
    std::uint8_t state = known.load(std::memory_order_relaxed);
    if (state == 0) {
      state = provablyDoomed(s, sl.kf, sl.kb) ? 1 : 2;
      known.store(state, std::memory_order_relaxed);
    }
    if (state == 1 && s.n_s > 0) {
      doomed[ndoomed++] = i;  // every attempt fails: straight to the fallback draws
    } else {
      active[nactive++] = i;
    }
  }
  for (int a = 0; a < s.n_s && nactive > 0; ++a) {
    // Stage A: this attempt's draws of every active sample, pairs laid out lane by lane.
    const int pair0 = (a * n) / 2, pair1 = (a * n + n - 1) / 2;
    const int npairs = pair1 - pair0 + 1;
    // Philox blocks covering [first pair, radius] of this attempt, all samples at once.
    int jobs = 0;
    const std::uint64_t lo_pos = pairPos(std::uint64_t(pair0), n), hi_pos = radiusPos(a, n);
    const int nblocks = int(hi_pos / 4 - lo_pos / 4) + 1;
    for (int ai = 0; ai < nactive; ++ai) {
      const Slot& sl = slots[active[ai]];
      for (int b = 0; b < nblocks; ++b, ++jobs) {
        job_stream[jobs] = first + sl.j;
        job_block[jobs] = lo_pos / 4 + std::uint64_t(b);
      }
    }
    philoxJobs(seed, job_stream, job_block, jobs, raw, kMaxJobs);
    int lanes = 0;
    for (int ai = 0; ai < nactive; ++ai) {
      Slot& sl = slots[active[ai]];
      sl.pair0 = pair0;
      sl.npairs = npairs;
      sl.lane0 = lanes;
      const std::uint64_t base = lo_pos / 4;
      const int job0 = ai * nblocks;
      const auto word = [&](std::uint64_t p) {
        return raw[(p & 3) * kMaxJobs + job0 + int(p / 4 - base)];
      };
      for (int q = pair0; q <= pair1; ++q, ++lanes) {
        const std::uint64_t p = pairPos(std::uint64_t(q), n);
        U1[lanes] = toOpenZero(word(p));
        U2[lanes] = toUniform(word(p + 1));
      }
      WR[ai] = toUniform(word(hi_pos));
    }
    const int padded = roundUp(lanes, W), padded_w = roundUp(nactive, W);
    for (int l = lanes; l < padded; ++l) U1[l] = 1.0, U2[l] = 0.0;
    for (int l = nactive; l < padded_w; ++l) WR[l] = 0.5;
    // Stage B: vectorised approximate normals and radii.
    boxMullerArrays(U1, U2, GC, GS, std::size_t(padded));
    rootArrays(WR, s.inv_n, RR, std::size_t(padded_w));
    // Stage C, pass 1 (no early exits, so that the samples overlap in the pipeline): the
    // approximate point, the state bounds, both bounding balls and the member of the other set
    // that rejected the previous attempt. Pass 2: the remaining member tests, then exact.
    for (int ai = 0; ai < nactive; ++ai) {
      Slot& sl = slots[active[ai]];
      for (int i = 0; i < n; ++i) {
        const int gi = a * n + i;
        const int lane = sl.lane0 + gi / 2 - pair0;
        g[i] = gi % 2 == 0 ? GC[lane] : GS[lane];
      }
      const PackedSets& src = sl.from_forward ? lib.forward() : lib.backward();
      double* xs = XA + std::size_t(ai) * P;
      if constexpr (N > 0) {
        constexpr int RW = Dims<N>::RW, C = Dims<N>::C;
        using V = typename Vec<RW>::d;
        V acc{};
        for (int c = 0; c < C; ++c) acc += load<RW>(g + c * RW) * load<RW>(g + c * RW);
        const double norm2 = hsum<RW>(acc);
        if (!(norm2 > 1e-200)) {
          status[ai] = 2;  // the exact path decides (and detects g = 0)
          continue;
        }
        const double scale = RR[ai] / std::sqrt(norm2);
        for (int c = 0; c < C; ++c) store<RW>(z + c * RW, load<RW>(g + c * RW) * scale);
        affineApprox<N>(src.centerOf(sl.src_k, P), src.cholOf(sl.src_k, n, P), z, n, P, xs);
        const PackedSets& oth = sl.from_forward ? lib.backward() : lib.forward();
        const int ko = sl.from_forward ? sl.kb : sl.kf;
        const double* qo = oth.centerOf(ko, P);
        const double* qs = src.centerOf(sl.src_k, P);
        unsigned outside = 0;
        V so{}, ss{};
        for (int c = 0; c < C; ++c) {
          const V xv = load<RW>(xs + c * RW);
          outside |= bits<RW>((xv < load<RW>(s.lo + c * RW) - sl.dx) |
                              (xv > load<RW>(s.hi + c * RW) + sl.dx));
          const V dvo = xv - load<RW>(qo + c * RW), dvs = xv - load<RW>(qs + c * RW);
          store<RW>(d + c * RW, dvo);
          so += dvo * dvo;
          ss += dvs * dvs;
        }
        const double dist_o = hsum<RW>(so), dist_s = hsum<RW>(ss);
        bool reject = outside != 0 || dist_o > (sl.from_forward ? sl.rB2 : sl.rF2) ||
                      dist_s > (sl.from_forward ? sl.rF2 : sl.rB2);
        if (!reject && sl.hint_other >= 0) {
          const double tau =
              oth.max_inv_chol_fro[ko] * (sl.dx + kRound * std::sqrt(dist_o)) + 1e-12;
          const double lim = (s.sqrt_thr_win + tau) * (s.sqrt_thr_win + tau);
          reject = invCholNorm2<N>(oth.invCholOf(ko, sl.hint_other, n, P), d, n, P) > lim;
        }
        status[ai] = reject ? 0 : 1;
      } else {
        double norm2 = 0.0;
        for (int i = 0; i < n; ++i) norm2 += g[i] * g[i];
        if (!(norm2 > 1e-200)) {
          status[ai] = 2;
          continue;
        }
        const double scale = RR[ai] / std::sqrt(norm2);
        for (int i = 0; i < n; ++i) z[i] = g[i] * scale;
        affineApprox<N>(src.centerOf(sl.src_k, P), src.cholOf(sl.src_k, n, P), z, n, P, xs);
        bool reject = false;
        for (int i = 0; i < n && !reject; ++i) {
          reject = xs[i] < s.lo[i] - sl.dx || xs[i] > s.hi[i] + sl.dx;
        }
        status[ai] = reject ? 0 : 1;
      }
    }
    int still = 0;
    for (int ai = 0; ai < nactive; ++ai) {
      Slot& sl = slots[active[ai]];
      const double* xs = XA + std::size_t(ai) * P;
      bool reject = status[ai] == 0;
      const bool approx = status[ai] == 1;
      // The other set first (usually the one that rejects), then the sampled one.
      Verdict v_other = kUnsure, v_src = kUnsure;
      if (approx && !reject) {
        v_other = sl.from_forward
                      ? classify<N>(s, false, sl.kb, -1, xs, sl.rB2, sl.dx, d, sl.hint_other)
                      : classify<N>(s, true, sl.kf, -1, xs, sl.rF2, sl.dx, d, sl.hint_other);
        reject = v_other == kOutside;
      }
      if (approx && !reject) {
        v_src = classify<N>(s, sl.from_forward, sl.src_k, sl.src_skip, xs,
                            sl.from_forward ? sl.rF2 : sl.rB2, sl.dx, d, sl.hint_src);
        reject = v_src == kOutside;
      }
      if (!reject) {
        double* xo = out.x + sl.j * std::size_t(n);
        const int r =
            exactAttempt<N>(s, sl, a, U1, U2, WR[ai], xo, d, v_src != kInside, v_other != kInside);
        if (r == 1) {
          out.fallback[sl.j] = 0;
          out.attempts[sl.j] = a + 1;
          continue;
        }
        if (r < 0) {  // a zero normal vector: RandomStream redraws; the oracle replays the sample
          oracleSample(lib.library(), s.lo, s.hi, s.n_s, T, seed, first + sl.j, xo, out.t + sl.j,
                       out.fallback + sl.j, out.attempts + sl.j);
          fallbacks += out.fallback[sl.j];
          continue;
        }
      }
      active[still++] = active[ai];
    }
    nactive = still;
  }
  // Lines 14-15: uniform fallback over the state bounds, after all n_s attempts' draws.
  const std::uint64_t box = 1 + 2 * ((std::uint64_t(s.n_s) * n + 1) / 2) + std::uint64_t(s.n_s);
  for (int di = 0; di < ndoomed; ++di) active[nactive++] = doomed[di];
  for (int ai = 0; ai < nactive; ++ai) {
    Slot& sl = slots[active[ai]];
    double* xo = out.x + sl.j * std::size_t(n);
    for (int i = 0; i < n; ++i) {
      xo[i] = std::fma(s.hi[i] - s.lo[i], toUniform(sl.stream.at(box + i)), s.lo[i]);
    }
    out.fallback[sl.j] = 1;
    out.attempts[sl.j] = s.n_s;
    ++fallbacks;
  }
  return fallbacks;
}

template <int N>
std::size_t samplerImpl(const Sampler& s, double T, std::uint64_t seed, std::uint64_t first,
                        std::size_t begin, std::size_t end, const SampleBatchView& out) {
  std::size_t fallbacks = 0;
  for (std::size_t b = begin; b < end; b += kGroup) {
    fallbacks += groupRun<N>(s, T, seed, first, b, std::min(end, b + kGroup), out);
  }
  return fallbacks;
}

}  // namespace

std::size_t samplerRange(const SamplerParams& p, double T, std::uint64_t seed, std::uint64_t first,
                         std::size_t begin, std::size_t end, const SampleBatchView& out) {
  const PackedLibrary& lib = *p.lib;
  const double thr = lib.threshold(), win = lib.exactWindow();
  const Sampler s{lib, p.lower, p.upper, p.n_s, lib.dimension(), lib.paddedDimension(),
                  1.0 / static_cast<double>(lib.dimension()), thr, win, std::sqrt(thr + win),
                  std::sqrt(thr - win), p.doomed};
  switch (lib.dimension()) {
    case 2: return samplerImpl<2>(s, T, seed, first, begin, end, out);
    case 4: return samplerImpl<4>(s, T, seed, first, begin, end, out);
    case 6: return samplerImpl<6>(s, T, seed, first, begin, end, out);
    case 8: return samplerImpl<8>(s, T, seed, first, begin, end, out);
    default: return samplerImpl<0>(s, T, seed, first, begin, end, out);
  }
}

void approxBoxMuller(const double* u1, const double* u2, double* c, double* s, std::size_t count) {
  for (std::size_t i = 0; i < count; i += W) {
    alignas(64) double a[W], b[W], rc[W], rs[W];
    for (int l = 0; l < W; ++l) {
      a[l] = i + l < count ? u1[i + l] : 1.0;
      b[l] = i + l < count ? u2[i + l] : 0.0;
    }
    boxMullerArrays(a, b, rc, rs, W);
    for (int l = 0; l < W && i + l < count; ++l) c[i + l] = rc[l], s[i + l] = rs[l];
  }
}

void approxRoot(const double* w, double inv_n, double* r, std::size_t count) {
  for (std::size_t i = 0; i < count; i += W) {
    alignas(64) double a[W], ra[W];
    for (int l = 0; l < W; ++l) a[l] = i + l < count ? w[i + l] : 0.5;
    rootArrays(a, inv_n, ra, W);
    for (int l = 0; l < W && i + l < count; ++l) r[i + l] = ra[l];
  }
}

}  // namespace tie::kernels::detail
