#pragma once
// Vectorised approximations of sqrt, log, exp and (cos, sin)(2 pi u), and the two array loops the
// sampler's prefilter builds from them: Box-Muller normals and the radius w^(1/n). A file of its
// own: pure arithmetic, no sampler state; the accuracy test reaches it through the kernel table's
// approx_box_muller / approx_root (simd_math.cpp).
//
// Prefilter only: these values never reach a returned sample. Relative errors are ~1e-15; the
// sampler's margins assume 1e-10 on the unit-ball point, and the accuracy test checks 1e-13.
#ifndef TIE_ISA_NS
#error "simd_math.hpp belongs to the ISA region: include it after isa_begin.hpp"
#endif

#include "simd.hpp"

namespace tie::kernels::detail::TIE_ISA_NS::simd {

inline vd vsqrt(vd x) {
#if TIE_HAVE_AVX512
  // maskz form: GCC 12 warns about _mm512_undefined_pd inside _mm512_sqrt_pd
  return reinterpret_cast<vd>(_mm512_maskz_sqrt_pd(__mmask8(0xff), reinterpret_cast<__m512d>(x)));
#elif TIE_HAVE_AVX2
  return reinterpret_cast<vd>(_mm256_sqrt_pd(reinterpret_cast<__m256d>(x)));
#elif TIE_HAVE_SSE2
  return reinterpret_cast<vd>(_mm_sqrt_pd(reinterpret_cast<__m128d>(x)));
#else
  vd r;
  for (int l = 0; l < W; ++l) r[l] = std::sqrt(x[l]);
  return r;
#endif
}

// c[0] x^(N-1) + c[1] x^(N-2) + ... + c[N-1] by Horner's rule: one FMA per coefficient, highest
// first.
template <std::size_t N>
inline vd horner(vd x, const std::array<double, N>& c) {
  vd p = splat<W>(c[0]);
  for (std::size_t i = 1; i < N; ++i) p = madd(p, x, c[i]);
  return p;
}

// Integers k with |k| < 2^51 and doubles, through the mantissa of 1.5 2^52 (its last bit weighs
// 1): exact, and whole-vector on every ISA, where a conversion instruction between 64-bit
// integers and doubles needs AVX-512 DQ (elsewhere the compiler converts lane by lane).
inline constexpr double kIntMagic = 0x1.8p52;
inline constexpr std::int64_t kIntMagicBits = 0x4338000000000000LL;
inline vd smallIntToDouble(vi k) {
  return (vd)(k + kIntMagicBits) - kIntMagic;
}
// The integer t - 1.5 2^52 of t = x + kIntMagic (x rounded to the nearest integer).
inline vi magicToInt(vd t) {
  return (vi)t - kIntMagicBits;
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
  const vd p = horner(s2, std::array{1.0 / 23, 1.0 / 21, 1.0 / 19, 1.0 / 17, 1.0 / 15, 1.0 / 13,
                                     1.0 / 11, 1.0 / 9, 1.0 / 7, 1.0 / 5, 1.0 / 3, 1.0});
  return madd(smallIntToDouble(e), std::numbers::ln2, (s + s) * p);
}

// exp(y) for y in [-700, 0].
inline vd vexp(vd y) {
  y = y < -700.0 ? splat<W>(-700.0) : y;
  const vd k_magic = y * std::numbers::log2e + kIntMagic;
  const vd kd = k_magic - kIntMagic;
  const vd r = (y - kd * 0x1.62e42fefa3800p-1) - kd * 0x1.ef35793c76730p-45;
  // e^r = sum r^k / k!, k = 0 .. 13 (1/13! first)
  const vd p =
      horner(r, std::array{1.0 / 6227020800.0, 1.0 / 479001600.0, 1.0 / 39916800.0, 1.0 / 3628800.0,
                           1.0 / 362880.0, 1.0 / 40320.0, 1.0 / 5040.0, 1.0 / 720.0, 1.0 / 120.0,
                           1.0 / 24.0, 1.0 / 6.0, 0.5, 1.0, 1.0});
  return p * (vd)((magicToInt(k_magic) + 1023) << 52);
}

// (cos, sin) of 2 pi u for u in [0, 1], reduced exactly in u.
inline void vsincos2pi(vd u, vd& c, vd& s) {
  const vd x = u * 4.0;
  const vd q_magic = x + kIntMagic;
  const vd r = (x - (q_magic - kIntMagic)) * (std::numbers::pi / 2);
  const vi q = magicToInt(q_magic) & 3;
  const vd r2 = r * r;
  // sin r = r + r^3 (-1/3! + r^2/5! - ...), cos r = 1 + r^2 (-1/2! + r^2/4! - ...): Taylor to
  // r^15 / r^16 (|r| <= pi / 4)
  const vd sp = horner(r2, std::array{-1.0 / 1307674368000.0, 1.0 / 6227020800.0, -1.0 / 39916800.0,
                                      1.0 / 362880.0, -1.0 / 5040.0, 1.0 / 120.0, -1.0 / 6.0});
  const vd sn = madd(r * r2, sp, r);
  const vd cp =
      horner(r2, std::array{1.0 / 20922789888000.0, -1.0 / 87178291200.0, 1.0 / 479001600.0,
                            -1.0 / 3628800.0, 1.0 / 40320.0, -1.0 / 720.0, 1.0 / 24.0, -0.5});
  const vd cs = madd(r2, cp, 1.0);
  // quadrant q: (cos, sin) = (c, s), (-s, c), (-c, -s), (s, -c) of the reduced angle
  const vi odd = (q & 1) != 0;
  const vd base_c = odd ? sn : cs, base_s = odd ? cs : sn;
  const vi neg_c = (q == 1) | (q == 2), neg_s = q >= 2;
  c = neg_c ? -base_c : base_c;
  s = neg_s ? -base_s : base_s;
}

inline void boxMullerArrays(const double* u1, const double* u2, double* c, double* s,
                            std::size_t count) {
  for (std::size_t i = 0; i < count; i += W) {  // arrays are padded to a multiple of W
    const vd rho = vsqrt(-2.0 * vlog(load<W>(u1 + i)));
    vd cs, sn;
    vsincos2pi(load<W>(u2 + i), cs, sn);
    store<W>(c + i, rho * cs);
    store<W>(s + i, rho * sn);
  }
}

inline void rootArrays(const double* w, double inv_n, double* r, std::size_t count) {
  for (std::size_t i = 0; i < count; i += W) {
    const vd x = load<W>(w + i);
    const vd r0 = vexp(vlog(x) * inv_n);
    store<W>(r + i, x == 0.0 ? splat<W>(0.0) : r0);  // pow(0, 1/n) = 0
  }
}

}  // namespace tie::kernels::detail::TIE_ISA_NS::simd
