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
  vd p = splat<W>(1.0 / 6227020800.0);  // 1/13!
  p = p * r + 1.0 / 479001600.0;        // 1/12!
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

inline double toUniform(std::uint64_t u) {
  return static_cast<double>(u >> 11) * 0x1.0p-53;
}
inline double toOpenZero(std::uint64_t u) {
  return (static_cast<double>(u >> 11) + 1.0) * 0x1.0p-53;
}

typedef std::uint64_t vu __attribute__((vector_size(8 * W)));

// Philox4x64-10 of counters {c0, 0, 0, 0} under keys {seed, k1}, lane by lane (exactly
// r123::Philox4x64; the 64 x 64 -> 128-bit products from 32-bit halves).
// Lane-wise (a mod 2^32) * (b mod 2^32), the full 64-bit product (vpmuludq where there is one).
inline vu mul32(vu a, vu b) {
#if TIE_KERNELS_SIMD && defined(__AVX512F__)
  // maskz form: GCC 12 warns about _mm512_undefined_epi32 inside _mm512_mul_epu32
  return reinterpret_cast<vu>(_mm512_maskz_mul_epu32(__mmask8(0xff), reinterpret_cast<__m512i>(a),
                                                     reinterpret_cast<__m512i>(b)));
#elif TIE_KERNELS_SIMD && defined(__AVX2__)
  return reinterpret_cast<vu>(
      _mm256_mul_epu32(reinterpret_cast<__m256i>(a), reinterpret_cast<__m256i>(b)));
#else
  return (a & 0xffffffffu) * (b & 0xffffffffu);
#endif
}

inline void philoxVec(std::uint64_t seed, vu c0, vu k1, vu& o0, vu& o1, vu& o2, vu& o3) {
  const auto mulhilo = [](vu a, std::uint64_t b, vu& hi) {
    const vu bl = vu{} + (b & 0xffffffffu), bh = vu{} + (b >> 32), ah = a >> 32;
    const vu ll = mul32(a, bl), lh = mul32(a, bh), hl = mul32(ah, bl), hh = mul32(ah, bh);
    const vu mid = (ll >> 32) + (lh & 0xffffffffu) + (hl & 0xffffffffu);
    hi = hh + (lh >> 32) + (hl >> 32) + (mid >> 32);
    return a * b;
  };
  vu c1{}, c2{}, c3{};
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
  o0 = c0, o1 = c1, o2 = c2, o3 = c3;
}

// Philox blocks of `count` jobs at once: out[w * stride + j] = word w of block[j] of stream[j].
void philoxJobs(std::uint64_t seed, const std::uint64_t* stream, const std::uint64_t* block,
                int count, std::uint64_t* out, int stride) {
  int j = 0;
#if TIE_KERNELS_SIMD
  for (; j + W <= count; j += W) {
    vu c0, k1, o[4];
    std::memcpy(&c0, block + j, sizeof c0);
    std::memcpy(&k1, stream + j, sizeof k1);
    philoxVec(seed, c0, k1, o[0], o[1], o[2], o[3]);
    for (int w = 0; w < 4; ++w) std::memcpy(out + w * stride + j, &o[w], sizeof o[w]);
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

constexpr int kGroup = 64;        // samples evaluated together, attempt by attempt
constexpr double kEpsZ = 1e-10;   // bound on ||z_approx - z|| in the unit ball
constexpr double kRound = 1e-13;  // relative rounding allowance of a length-n dot product
constexpr int kMaxPairs = 33;     // pairs one attempt touches, n <= 64

struct Slot {
  std::size_t j = 0;  // position in the output batch
  Stream stream;
  double t = 0.0;
  int kf = 0, kb = 0;
  bool from_forward = true;
  int src_k = 0, src_skip = 0;         // sampled set / its least-volume member
  double dx = 0.0;                     // bound on |x_approx - x| (2-norm)
  double rF2 = 0.0, rB2 = 0.0;         // squared bounding-ball radii inflated by dx
  int hint_other = -1, hint_src = -1;  // members that rejected the previous attempt
  std::uint64_t cw[4] = {};            // dynamic path: the last Philox block drawn (see there)
};

// std::lround for x >= 0 (ReachLibrary::nearestIndex), without the libm call: x - trunc(x) is
// exact.
inline int nearestStep(double x) {
  const double r = std::trunc(x);
  return static_cast<int>(r) + (x - r >= 0.5 ? 1 : 0);
}

inline std::uint64_t pairPos(std::uint64_t q, int n) {
  return 1 + 2 * q + (2 * q) / n;
}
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

// x_approx = q + L z for the dynamic path (rows padded to P, a multiple of W); any column order,
// the result only feeds margins. (The lane path does this across samples, in groupRunLanes.)
inline void affineApprox(const double* q, const double* L, const double* z, int n, int P,
                         double* x) {
  for (int r0 = 0; r0 < P; r0 += W) {
    vd acc = load<W>(q + r0);
    for (int j = 0; j < n; ++j) acc += load<W>(L + std::size_t(j) * P + r0) * splat<W>(z[j]);
    store<W>(x + r0, acc);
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
    // Four members at a time (four independent FMA chains), stopping after the first four that
    // hold an outside verdict.
    constexpr int kChunk = 4;
    double v[kChunk];
    for (int m0 = 0; m0 < S.members; m0 += kChunk) {
      const int c = std::min(kChunk, S.members - m0);
      if constexpr (N > 0) invCholNorm2Many<N>(S.invCholOf(k, m0, n, P), c, d, v);
      for (int m = m0; m < m0 + c; ++m) {
        if (m == skip) continue;
        if (v[m - m0] > lim) {
          hint = m;
          return kOutside;
        }
        inside = inside && v[m - m0] < in_lim;
      }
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
int exactAttempt(const Sampler& s, Slot& slot, int a, int ai, const double* u1, const double* u2,
                 double w, double* x, double* scratch, bool check_src, bool check_other) {
  const int n = N > 0 ? N : s.n;
  const int P = N > 0 ? Dims<N>::P : s.P;
  double g[64];
  double pu1[kMaxPairs], pu2[kMaxPairs], pc[kMaxPairs], ps[kMaxPairs];
  const int pair0 = (a * n) / 2, npairs = (a * n + n - 1) / 2 - pair0 + 1;
  for (int pp = 0; pp < npairs; ++pp) {
    pu1[pp] = u1[pp * kGroup + ai];
    pu2[pp] = u2[pp * kGroup + ai];
  }
  exactPairs(pu1, pu2, npairs, pc, ps);  // RandomStream::normal
  for (int i = 0; i < n; ++i) {
    const int gi = a * n + i;
    const int pi = gi / 2 - pair0;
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
  if (check_src &&
      !setContains<N>(s.lib, slot.from_forward, slot.src_k, x, scratch, slot.src_skip)) {
    return 0;
  }
  const int other_k = slot.from_forward ? slot.kb : slot.kf;
  return !check_other || setContains<N>(s.lib, !slot.from_forward, other_k, x, scratch) ? 1 : 0;
}

// The set-up of sample j shared by both group layouts: t from word 0 of block 0 (word0), the grid
// pair, the sampled set, the error margins. Returns true if every attempt provably fails.
bool initSlot(const Sampler& s, double T, std::uint64_t seed, std::uint64_t first, std::size_t j,
              std::uint64_t word0, Slot& sl, const SampleBatchView& out) {
  const PackedLibrary& lib = s.lib;
  const int last = lib.lastIndex();
  const double delta = lib.delta();
  sl.j = j;
  sl.stream.key = r123::Philox4x64::key_type{{seed, first + j}};
  sl.stream.block = ~std::uint64_t(0);
  // TimeInformedSampler::sample: t = 0 + (T - 0) * uniform() (contracted to an FMA).
  sl.t = std::fma(toUniform(word0), T - 0.0, 0.0);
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
  out.t[j] = sl.t;
  std::atomic<std::uint8_t>& known = s.doomed[std::size_t(sl.kf) * (last + 1) + sl.kb];
  std::uint8_t state = known.load(std::memory_order_relaxed);
  if (state == 0) {
    state = provablyDoomed(s, sl.kf, sl.kb) ? 1 : 2;
    known.store(state, std::memory_order_relaxed);
  }
  return state == 1 && s.n_s > 0;
}

// Lines 14-15: the uniform fallback over the state bounds, after all n_s attempts' draws.
void drawFallback(const Sampler& s, Slot& sl, const SampleBatchView& out) {
  const std::uint64_t box = 1 + 2 * ((std::uint64_t(s.n_s) * s.n + 1) / 2) + std::uint64_t(s.n_s);
  double* xo = out.x + sl.j * std::size_t(s.n);
  for (int i = 0; i < s.n; ++i) {
    xo[i] = std::fma(s.hi[i] - s.lo[i], toUniform(sl.stream.at(box + i)), s.lo[i]);
  }
  out.fallback[sl.j] = 1;
  out.attempts[sl.j] = s.n_s;
}

// Pass 2 of attempt a for one sample that pass 1 did not reject. approx: xs (P values, zero
// padded) is its approximate point; otherwise only the exact path decides. The member of the
// other set that rejected the previous attempt first, then the other set (usually the one that
// rejects), then the sampled one, then the exact attempt. Returns true when the sample is done
// (accepted, or replayed by the oracle).
template <int N>
bool decideAttempt(const Sampler& s, Slot& sl, int a, int lane, bool approx, const double* xs,
                   const double* U1, const double* U2, double w, double T, std::uint64_t seed,
                   std::uint64_t first, const SampleBatchView& out, std::size_t& fallbacks,
                   double* d) {
  const PackedLibrary& lib = s.lib;
  const int n = N > 0 ? N : s.n;
  const int P = N > 0 ? Dims<N>::P : s.P;
  if (approx && sl.hint_other >= 0) {
    const PackedSets& oth = sl.from_forward ? lib.backward() : lib.forward();
    const int ko = sl.from_forward ? sl.kb : sl.kf;
    const double* qo = oth.centerOf(ko, P);
    double dist_o = 0.0;
    for (int r = 0; r < P; ++r) {
      d[r] = xs[r] - qo[r];
      dist_o += d[r] * d[r];
    }
    const double tau = oth.max_inv_chol_fro[ko] * (sl.dx + kRound * std::sqrt(dist_o)) + 1e-12;
    const double lim = (s.sqrt_thr_win + tau) * (s.sqrt_thr_win + tau);
    if (invCholNorm2<N>(oth.invCholOf(ko, sl.hint_other, n, P), d, n, P) > lim) return false;
  }
  Verdict v_other = kUnsure, v_src = kUnsure;
  if (approx) {
    v_other = sl.from_forward
                  ? classify<N>(s, false, sl.kb, -1, xs, sl.rB2, sl.dx, d, sl.hint_other)
                  : classify<N>(s, true, sl.kf, -1, xs, sl.rF2, sl.dx, d, sl.hint_other);
    if (v_other == kOutside) return false;
    v_src = classify<N>(s, sl.from_forward, sl.src_k, sl.src_skip, xs,
                        sl.from_forward ? sl.rF2 : sl.rB2, sl.dx, d, sl.hint_src);
    if (v_src == kOutside) return false;
  }
  double* xo = out.x + sl.j * std::size_t(n);
  const int r =
      exactAttempt<N>(s, sl, a, lane, U1, U2, w, xo, d, v_src != kInside, v_other != kInside);
  if (r == 1) {
    out.fallback[sl.j] = 0;
    out.attempts[sl.j] = a + 1;
    return true;
  }
  if (r < 0) {  // a zero normal vector: RandomStream redraws; the oracle replays the sample
    oracleSample(lib.library(), s.lo, s.hi, s.n_s, T, seed, first + sl.j, xo, out.t + sl.j,
                 out.fallback + sl.j, out.attempts + sl.j);
    fallbacks += out.fallback[sl.j];
    return true;
  }
  return false;
}

// Compile-time (even) dimensions: the samples of a group keep their lane for every attempt, lane
// i = sample i, W lanes per vector; a lane block is skipped once none of its samples is drawing.
// Per sample, the sampled member's centre and factor (lower triangle) and the other set's centre
// are laid out by lane once per group, so every stage of an attempt (Philox, the uniforms,
// Box-Muller, the radius, q + L z, the state bounds, both bounding balls) is whole-vector work;
// only the survivors go on, one by one, to the member tests and the exact attempt.
template <int N>
struct LaneGroup {
  static constexpr int P = Dims<N>::P, TRI = N * (N + 1) / 2, NP = N / 2, G = kGroup;
  // Philox blocks one attempt touches (2 NP + 1 consecutive positions), at most.
  static constexpr int kBlocks = (2 * NP + 1 + 3) / 4 + 1;
  alignas(64) double SQ[N][G], SO[N][G], SL[TRI][G], DX[G], RO[G], RS[G];
  alignas(64) double U1[NP * G], U2[NP * G], GC[NP][G], GS[NP][G], WR[G], RR[G], XS[N][G];
  alignas(64) std::uint64_t STR[G], PW[kBlocks][4][G], CW[4][G];
  Slot slots[G];
};

template <int N>
std::size_t groupRunLanes(const Sampler& s, double T, std::uint64_t seed, std::uint64_t first,
                          std::size_t begin, std::size_t end, const SampleBatchView& out) {
  using LG = LaneGroup<N>;
  constexpr int P = LG::P, NP = LG::NP, G = LG::G;
  static_assert(N > 0 && N % 2 == 0 && G % W == 0 && G <= 64);
  thread_local LG lg;  // 60-90 KB: kept off the stack, reused by every group of the thread
  const PackedLibrary& lib = s.lib;
  const int m = static_cast<int>(end - begin);
  const int nb = (m + W - 1) / W;                       // lane blocks in use
  constexpr std::uint64_t kLaneMask = (1ull << W) - 1;  // the lanes of one vector
  std::uint64_t active = 0;
  std::size_t fallbacks = 0;
  alignas(64) double xs[P], d[64];
  const auto philoxBlock = [&](std::uint64_t block, std::uint64_t(*dst)[G], int off) {
    vu c0 = vu{} + block, k1, o[4];
    std::memcpy(&k1, lg.STR + off, sizeof k1);
    philoxVec(seed, c0, k1, o[0], o[1], o[2], o[3]);
    for (int w = 0; w < 4; ++w) std::memcpy(dst[w] + off, &o[w], sizeof o[w]);
  };
  for (int i = 0; i < nb * W; ++i) lg.STR[i] = first + begin + std::size_t(std::min(i, m - 1));
  for (int b = 0; b < nb; ++b) philoxBlock(0, lg.CW, b * W);  // block 0: the draws of t
  for (int i = 0; i < nb * W; ++i) {
    if (i >= m) {  // padding lanes: finite values, never active
      for (int r = 0; r < N; ++r) lg.SQ[r][i] = lg.SO[r][i] = 0.0;
      for (int t = 0; t < LG::TRI; ++t) lg.SL[t][i] = 0.0;
      lg.DX[i] = lg.RO[i] = lg.RS[i] = 0.0;
      continue;
    }
    Slot& sl = lg.slots[i];
    if (initSlot(s, T, seed, first, begin + std::size_t(i), lg.CW[0][i], sl, out)) {
      drawFallback(s, sl, out);  // every attempt fails: straight to the fallback draws
      ++fallbacks;
      continue;
    }
    active |= 1ull << i;
    const PackedSets& src = sl.from_forward ? lib.forward() : lib.backward();
    const PackedSets& oth = sl.from_forward ? lib.backward() : lib.forward();
    const double* qs = src.centerOf(sl.src_k, P);
    const double* L = src.cholOf(sl.src_k, N, P);
    const double* qo = oth.centerOf(sl.from_forward ? sl.kb : sl.kf, P);
    for (int r = 0; r < N; ++r) lg.SQ[r][i] = qs[r], lg.SO[r][i] = qo[r];
    for (int j = 0, t = 0; j < N; ++j)
      for (int r = j; r < N; ++r, ++t) lg.SL[t][i] = L[j * P + r];
    lg.DX[i] = sl.dx;
    lg.RO[i] = sl.from_forward ? sl.rB2 : sl.rF2;
    lg.RS[i] = sl.from_forward ? sl.rF2 : sl.rB2;
  }
  // CW holds block `cached` of every drawing lane's stream: consecutive attempts share a block
  // (the radius of attempt a and the first normals of a + 1), which is then not redrawn.
  std::uint64_t cached = 0;
  int nb_live = nb;  // lane blocks that may hold a drawing sample
  for (int a = 0; a < s.n_s && active; ++a) {
    // Once finished samples leave a block's worth of idle lanes, the drawing samples in the
    // highest lanes move (with their lane-ordered data) into the holes below: the fewest moves
    // that pack them into the lowest lane blocks. Lane order is not sample order; nothing depends
    // on it.
    const int count = __builtin_popcountll(active);
    if ((count + W - 1) / W < nb_live) {
      const std::uint64_t low = count >= 64 ? ~0ull : (1ull << count) - 1;
      for (std::uint64_t holes = low & ~active; holes; holes &= holes - 1) {
        const int dst = __builtin_ctzll(holes), i = 63 - __builtin_clzll(active & ~low);
        lg.slots[dst] = lg.slots[i];
        for (int r = 0; r < N; ++r) lg.SQ[r][dst] = lg.SQ[r][i], lg.SO[r][dst] = lg.SO[r][i];
        for (int t = 0; t < LG::TRI; ++t) lg.SL[t][dst] = lg.SL[t][i];
        lg.DX[dst] = lg.DX[i], lg.RO[dst] = lg.RO[i], lg.RS[dst] = lg.RS[i];
        lg.STR[dst] = lg.STR[i];
        for (int w = 0; w < 4; ++w) lg.CW[w][dst] = lg.CW[w][i];
        active = (active & ~(1ull << i)) | (1ull << dst);
      }
      nb_live = (count + W - 1) / W;
    }
    const int pair0 = a * NP;
    const std::uint64_t lo_pos = pairPos(std::uint64_t(pair0), N), hi_pos = radiusPos(a, N);
    const std::uint64_t b0 = lo_pos / 4 == cached ? cached + 1 : lo_pos / 4;
    const int nblk = int(hi_pos / 4 + 1 - b0);  // blocks to draw, b0 .. hi_pos / 4
    const auto word = [&](std::uint64_t p, int off) {
      vu v;
      std::memcpy(&v, (p / 4 < b0 ? lg.CW[p & 3] : lg.PW[p / 4 - b0][p & 3]) + off, sizeof v);
      return __builtin_convertvector(v >> 11, vd);  // exact: < 2^53
    };
    std::uint64_t reject = 0, tiny = 0;
    for (int b = 0; b < nb_live; ++b) {
      if (((active >> (b * W)) & kLaneMask) == 0) continue;
      const int off = b * W;
      for (int k = 0; k < nblk; ++k) philoxBlock(b0 + std::uint64_t(k), lg.PW[k], off);
      // RandomStream::uniformOpenZero / uniform, exactly (the exact path reads them too).
      for (int pp = 0; pp < NP; ++pp) {
        const std::uint64_t p = pairPos(std::uint64_t(pair0 + pp), N);
        store<W>(lg.U1 + pp * G + off, (word(p, off) + 1.0) * 0x1.0p-53);
        store<W>(lg.U2 + pp * G + off, word(p + 1, off) * 0x1.0p-53);
      }
      store<W>(lg.WR + off, word(hi_pos, off) * 0x1.0p-53);
      if (nblk > 0) {
        for (int w = 0; w < 4; ++w) std::memcpy(lg.CW[w] + off, lg.PW[nblk - 1][w] + off, W * 8);
      }
    }
    // Box-Muller and the radius over the live lanes at once (idle lanes hold finite uniforms).
    for (int pp = 0; pp < NP; ++pp) {
      boxMullerArrays(lg.U1 + pp * G, lg.U2 + pp * G, lg.GC[pp], lg.GS[pp],
                      std::size_t(nb_live * W));
    }
    rootArrays(lg.WR, s.inv_n, lg.RR, std::size_t(nb_live * W));
    for (int b = 0; b < nb_live; ++b) {
      if (((active >> (b * W)) & kLaneMask) == 0) continue;
      const int off = b * W;
      // Pass 1: the approximate point and its cheap tests, without early exits.
      vd g[N], norm2{};
      for (int i = 0; i < N; ++i) {
        g[i] = load<W>((i % 2 == 0 ? lg.GC[i / 2] : lg.GS[i / 2]) + off);
        norm2 += g[i] * g[i];
      }
      const vi small = ~(norm2 > 1e-200);  // also NaN, like the scalar test
      const vd scale = load<W>(lg.RR + off) / vsqrt(small ? splat<W>(1.0) : norm2);
      vd x[N];
      for (int r = 0; r < N; ++r) x[r] = load<W>(lg.SQ[r] + off);
      for (int j = 0, t = 0; j < N; ++j) {
        const vd zj = g[j] * scale;
        for (int r = j; r < N; ++r, ++t) x[r] += load<W>(lg.SL[t] + off) * zj;
      }
      const vd dx = load<W>(lg.DX + off);
      vi outside = vi{};
      vd so{}, ss{};
      for (int r = 0; r < N; ++r) {
        outside |= (x[r] < s.lo[r] - dx) | (x[r] > s.hi[r] + dx);
        const vd dvo = x[r] - load<W>(lg.SO[r] + off), dvs = x[r] - load<W>(lg.SQ[r] + off);
        so += dvo * dvo;
        ss += dvs * dvs;
        store<W>(lg.XS[r] + off, x[r]);
      }
      const vi rej = outside | (so > load<W>(lg.RO + off)) | (ss > load<W>(lg.RS + off));
      reject |= std::uint64_t(bits<W>(rej)) << off;
      tiny |= std::uint64_t(bits<W>(small)) << off;
    }
    cached = hi_pos / 4;
    // Pass 2, survivors in lane order (each sample's outcome depends on its own stream only).
    for (std::uint64_t go = active & (~reject | tiny); go; go &= go - 1) {
      const int i = __builtin_ctzll(go);
      const bool approx = ((tiny >> i) & 1u) == 0;
      if (approx) {
        for (int r = 0; r < N; ++r) xs[r] = lg.XS[r][i];
        for (int r = N; r < P; ++r) xs[r] = 0.0;
      }
      if (decideAttempt<N>(s, lg.slots[i], a, i, approx, xs, lg.U1, lg.U2, lg.WR[i], T, seed, first,
                           out, fallbacks, d)) {
        active &= ~(1ull << i);
      }
    }
  }
  // Lines 14-15 for the samples still drawing, their box coordinates W lanes at a time.
  const std::uint64_t box = 1 + 2 * ((std::uint64_t(s.n_s) * N + 1) / 2) + std::uint64_t(s.n_s);
  const std::uint64_t bb0 = box / 4;
  const int nbox = int((box + N - 1) / 4 - bb0 + 1);
  for (int b = 0; b < nb_live && active; ++b) {
    const std::uint64_t lanes = (active >> (b * W)) & kLaneMask;
    if (lanes == 0) continue;
    for (int k = 0; k < nbox; ++k) philoxBlock(bb0 + std::uint64_t(k), lg.PW[k], b * W);
    for (std::uint64_t left = lanes; left; left &= left - 1) {
      const int i = b * W + __builtin_ctzll(left);
      const Slot& sl = lg.slots[i];
      double* xo = out.x + sl.j * std::size_t(N);
      for (int c = 0; c < N; ++c) {
        const std::uint64_t p = box + std::uint64_t(c);
        const std::uint64_t u = lg.PW[p / 4 - bb0][p & 3][i];
        xo[c] = std::fma(s.hi[c] - s.lo[c], toUniform(u), s.lo[c]);  // sampleBox
      }
      out.fallback[sl.j] = 1;
      out.attempts[sl.j] = s.n_s;
      ++fallbacks;
    }
  }
  return fallbacks;
}

// Any dimension (n <= 64, rows padded): samples are compacted after every attempt and pass 1
// runs sample by sample.
std::size_t groupRunDynamic(const Sampler& s, double T, std::uint64_t seed, std::uint64_t first,
                            std::size_t begin, std::size_t end, const SampleBatchView& out) {
  const int n = s.n, P = s.P;
  const PackedLibrary& lib = s.lib;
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
  unsigned char status[kGroup];        // pass 1: 0 rejected, 1 go on, 2 exact only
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
    const bool dm = initSlot(s, T, seed, first, begin + std::size_t(i), raw[i], sl, out);
    for (int w = 0; w < 4; ++w) sl.cw[w] = raw[w * kMaxJobs + i];
    if (dm) {
      doomed[ndoomed++] = i;  // every attempt fails: straight to the fallback draws
    } else {
      active[nactive++] = i;
    }
  }
  // Every active sample holds this block of its stream in Slot::cw (see groupRunLanes).
  std::uint64_t cached_block = 0;
  for (int a = 0; a < s.n_s && nactive > 0; ++a) {
    // Stage A: this attempt's draws of every active sample; pair pp of active sample ai at lane
    // pp * kGroup + ai.
    const int pair0 = (a * n) / 2, pair1 = (a * n + n - 1) / 2;
    const int npairs = pair1 - pair0 + 1;
    int jobs = 0;
    const std::uint64_t lo_pos = pairPos(std::uint64_t(pair0), n), hi_pos = radiusPos(a, n);
    const std::uint64_t b0 = lo_pos / 4 == cached_block ? cached_block + 1 : lo_pos / 4;
    const int nblocks = int(hi_pos / 4 + 1 - b0);  // blocks to draw, b0 .. hi_pos / 4
    for (int ai = 0; ai < nactive; ++ai) {
      const Slot& sl = slots[active[ai]];
      for (int b = 0; b < nblocks; ++b, ++jobs) {
        job_stream[jobs] = first + sl.j;
        job_block[jobs] = b0 + std::uint64_t(b);
      }
    }
    philoxJobs(seed, job_stream, job_block, jobs, raw, kMaxJobs);
    for (int ai = 0; ai < nactive; ++ai) {
      Slot& sl = slots[active[ai]];
      const int job0 = ai * nblocks;
      const auto word = [&](std::uint64_t p) {
        return p / 4 < b0 ? sl.cw[p & 3] : raw[(p & 3) * kMaxJobs + job0 + int(p / 4 - b0)];
      };
      for (int q = pair0; q <= pair1; ++q) {
        const std::uint64_t p = pairPos(std::uint64_t(q), n);
        U1[(q - pair0) * kGroup + ai] = toOpenZero(word(p));
        U2[(q - pair0) * kGroup + ai] = toUniform(word(p + 1));
      }
      WR[ai] = toUniform(word(hi_pos));
      if (nblocks > 0) {
        for (int w = 0; w < 4; ++w) sl.cw[w] = raw[w * kMaxJobs + job0 + nblocks - 1];
      }
    }
    cached_block = hi_pos / 4;
    const int padded_w = roundUp(nactive, W);
    for (int pp = 0; pp < npairs; ++pp)
      for (int l = nactive; l < padded_w; ++l) U1[pp * kGroup + l] = 1.0, U2[pp * kGroup + l] = 0.0;
    for (int l = nactive; l < padded_w; ++l) WR[l] = 0.5;
    // Stage B: vectorised approximate normals and radii.
    for (int pp = 0; pp < npairs; ++pp) {
      const int o = pp * kGroup;
      boxMullerArrays(U1 + o, U2 + o, GC + o, GS + o, std::size_t(padded_w));
    }
    rootArrays(WR, s.inv_n, RR, std::size_t(padded_w));
    // Stage C, pass 1: the approximate point and the state bounds.
    for (int ai = 0; ai < nactive; ++ai) {
      Slot& sl = slots[active[ai]];
      for (int i = 0; i < n; ++i) {
        const int gi = a * n + i;
        const int lane = (gi / 2 - pair0) * kGroup + ai;
        g[i] = gi % 2 == 0 ? GC[lane] : GS[lane];
      }
      const PackedSets& src = sl.from_forward ? lib.forward() : lib.backward();
      double* xs = XA + std::size_t(ai) * P;
      double norm2 = 0.0;
      for (int i = 0; i < n; ++i) norm2 += g[i] * g[i];
      if (!(norm2 > 1e-200)) {
        status[ai] = 2;  // the exact path decides (and detects g = 0)
        continue;
      }
      const double scale = RR[ai] / std::sqrt(norm2);
      for (int i = 0; i < n; ++i) z[i] = g[i] * scale;
      affineApprox(src.centerOf(sl.src_k, P), src.cholOf(sl.src_k, n, P), z, n, P, xs);
      bool reject = false;
      for (int i = 0; i < n && !reject; ++i) {
        reject = xs[i] < s.lo[i] - sl.dx || xs[i] > s.hi[i] + sl.dx;
      }
      status[ai] = reject ? 0 : 1;
    }
    // Pass 2.
    int still = 0;
    for (int ai = 0; ai < nactive; ++ai) {
      if (status[ai] != 0 &&
          decideAttempt<0>(s, slots[active[ai]], a, ai, status[ai] == 1, XA + std::size_t(ai) * P,
                           U1, U2, WR[ai], T, seed, first, out, fallbacks, d)) {
        continue;
      }
      active[still++] = active[ai];
    }
    nactive = still;
  }
  for (int di = 0; di < ndoomed; ++di) active[nactive++] = doomed[di];
  for (int ai = 0; ai < nactive; ++ai) {
    drawFallback(s, slots[active[ai]], out);
    ++fallbacks;
  }
  return fallbacks;
}

template <int N>
std::size_t samplerImpl(const Sampler& s, double T, std::uint64_t seed, std::uint64_t first,
                        std::size_t begin, std::size_t end, const SampleBatchView& out) {
  std::size_t fallbacks = 0;
  for (std::size_t b = begin; b < end; b += kGroup) {
    const std::size_t e = std::min(end, b + kGroup);
    if constexpr (N > 0) {
      fallbacks += groupRunLanes<N>(s, T, seed, first, b, e, out);
    } else {
      fallbacks += groupRunDynamic(s, T, seed, first, b, e, out);
    }
  }
  return fallbacks;
}

}  // namespace

std::size_t samplerRange(const SamplerParams& p, double T, std::uint64_t seed, std::uint64_t first,
                         std::size_t begin, std::size_t end, const SampleBatchView& out) {
  const PackedLibrary& lib = *p.lib;
  const double thr = lib.threshold(), win = lib.exactWindow();
  const Sampler s{lib,
                  p.lower,
                  p.upper,
                  p.n_s,
                  lib.dimension(),
                  lib.paddedDimension(),
                  1.0 / static_cast<double>(lib.dimension()),
                  thr,
                  win,
                  std::sqrt(thr + win),
                  std::sqrt(thr - win),
                  p.doomed};
  switch (lib.dimension()) {
    case 2:
      return samplerImpl<2>(s, T, seed, first, begin, end, out);
    case 4:
      return samplerImpl<4>(s, T, seed, first, begin, end, out);
    case 6:
      return samplerImpl<6>(s, T, seed, first, begin, end, out);
    case 8:
      return samplerImpl<8>(s, T, seed, first, begin, end, out);
    default:
      return samplerImpl<0>(s, T, seed, first, begin, end, out);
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
