#pragma once
// Minimal portable SIMD layer over GCC/Clang vector extensions, for the kernel sources of the ISA
// region (isa_begin.hpp). W doubles per register: 8 with AVX-512, 4 with AVX2, 2 with the
// baseline's SSE2, 1 with TIE_KERNELS_SIMD=0 (plain loops).
//
// The project is built with -ffp-contract=off (the engine's PUBLIC compile options), so a * b + c
// is never fused behind our back; where a kernel wants a fused multiply-add (the prefilters'
// dot products and polynomials, whose error margins hold with or without it), it says so with
// madd(), which is one FMA instruction where the ISA has one and a multiply and an add elsewhere.
#ifndef TIE_ISA_NS
#error "simd.hpp belongs to the ISA region: include it after isa_begin.hpp"
#endif

namespace tie::kernels::detail::TIE_ISA_NS::simd {

#if TIE_HAVE_AVX512
inline constexpr int W = 8;
#elif TIE_HAVE_AVX2
inline constexpr int W = 4;
#elif TIE_HAVE_SSE2
inline constexpr int W = 2;
#else
inline constexpr int W = 1;
#endif

template <int L>
struct Vec {
  typedef double d __attribute__((vector_size(8 * L)));
  typedef std::int64_t i __attribute__((vector_size(8 * L)));
  typedef std::uint64_t u __attribute__((vector_size(8 * L)));
};
using vd = Vec<W>::d;
using vi = Vec<W>::i;
using vu = Vec<W>::u;

template <int L>
inline typename Vec<L>::d load(const double* p) {
  typename Vec<L>::d v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
template <int L>
inline void store(double* p, typename Vec<L>::d v) {
  std::memcpy(p, &v, sizeof v);
}
template <int L>
inline typename Vec<L>::d splat(double s) {
  return typename Vec<L>::d{} + s;
}
template <int L>
inline double hsum(typename Vec<L>::d v) {
  if constexpr (L == 1) {
    return v[0];
  } else if constexpr (L == 8) {
    const Vec<4>::d q =
        __builtin_shufflevector(v, v, 0, 1, 2, 3) + __builtin_shufflevector(v, v, 4, 5, 6, 7);
    return hsum<4>(q);
#if TIE_HAVE_AVX2
  } else if constexpr (L == 4) {
    const __m256d x = reinterpret_cast<__m256d>(v);
    const __m128d h = _mm_add_pd(_mm256_castpd256_pd128(x), _mm256_extractf128_pd(x, 1));
    return _mm_cvtsd_f64(_mm_add_sd(h, _mm_unpackhi_pd(h, h)));
#endif
#if TIE_HAVE_SSE2
  } else if constexpr (L == 2) {
    const __m128d h = reinterpret_cast<__m128d>(v);
    return _mm_cvtsd_f64(_mm_add_sd(h, _mm_unpackhi_pd(h, h)));
#endif
  } else {
    constexpr int H = L / 2;
    typename Vec<H>::d lo, hi;
    std::memcpy(&lo, &v, sizeof lo);
    std::memcpy(&hi, reinterpret_cast<const char*>(&v) + sizeof lo, sizeof hi);
    return hsum<H>(lo + hi);
  }
}
// Lane m of sums = the sum of v[m]'s lanes, for four vectors at once (fewer shuffles than four
// hsum). An output argument: a 4-lane vector is wider than the baseline's registers, and
// returning it by value would depend on the ISA's calling convention.
template <int L>
inline void sum4(const typename Vec<L>::d* v, Vec<4>::d& sums) {
  if constexpr (L == 1) {
    sums = Vec<4>::d{v[0][0], v[1][0], v[2][0], v[3][0]};
  } else if constexpr (L == 2) {
    const Vec<2>::d a = __builtin_shufflevector(v[0], v[1], 0, 2) +
                        __builtin_shufflevector(v[0], v[1], 1, 3);  // (v0, v1)
    const Vec<2>::d b = __builtin_shufflevector(v[2], v[3], 0, 2) +
                        __builtin_shufflevector(v[2], v[3], 1, 3);  // (v2, v3)
    sums = __builtin_shufflevector(a, b, 0, 1, 2, 3);
  } else if constexpr (L == 4) {
    const Vec<4>::d a = __builtin_shufflevector(v[0], v[1], 0, 4, 2, 6) +
                        __builtin_shufflevector(v[0], v[1], 1, 5, 3, 7);
    const Vec<4>::d b = __builtin_shufflevector(v[2], v[3], 0, 4, 2, 6) +
                        __builtin_shufflevector(v[2], v[3], 1, 5, 3, 7);
    sums = __builtin_shufflevector(a, b, 0, 1, 4, 5) + __builtin_shufflevector(a, b, 2, 3, 6, 7);
  } else {
    typename Vec<L / 2>::d half[4];
    for (int m = 0; m < 4; ++m) {
      typename Vec<L / 2>::d lo, hi;
      std::memcpy(&lo, &v[m], sizeof lo);
      std::memcpy(&hi, reinterpret_cast<const char*>(&v[m]) + sizeof lo, sizeof hi);
      half[m] = lo + hi;
    }
    sum4<L / 2>(half, sums);
  }
}

// Bit l set iff lane l of the comparison result m is true. (By reference: a mask wider than the
// ISA's registers, Vec<4> in the baseline, must not cross a call by value.)
template <int L>
inline unsigned bits(const typename Vec<L>::i& m) {
#if TIE_HAVE_AVX512
  if constexpr (L == 8) return _mm512_movepi64_mask(reinterpret_cast<__m512i>(m));
#endif
#if TIE_HAVE_AVX2
  if constexpr (L == 4) return unsigned(_mm256_movemask_pd(reinterpret_cast<__m256d>(m)));
#endif
#if TIE_HAVE_SSE2
  if constexpr (L == 2) return unsigned(_mm_movemask_pd(reinterpret_cast<__m128d>(m)));
#endif
  unsigned r = 0;
  for (int l = 0; l < L; ++l) r |= unsigned(m[l] != 0) << l;
  return r;
}
// a * b + c, fused where the ISA has an FMA instruction (see the top of this file).
template <int L>
inline typename Vec<L>::d madd(typename Vec<L>::d a, typename Vec<L>::d b, typename Vec<L>::d c) {
#if TIE_HAVE_AVX512
  if constexpr (L == 8) {
    return reinterpret_cast<typename Vec<L>::d>(_mm512_fmadd_pd(
        reinterpret_cast<__m512d>(a), reinterpret_cast<__m512d>(b), reinterpret_cast<__m512d>(c)));
  }
#endif
#if TIE_HAVE_FMA
  if constexpr (L == 4) {
    return reinterpret_cast<typename Vec<L>::d>(_mm256_fmadd_pd(
        reinterpret_cast<__m256d>(a), reinterpret_cast<__m256d>(b), reinterpret_cast<__m256d>(c)));
  } else if constexpr (L == 2) {
    return reinterpret_cast<typename Vec<L>::d>(_mm_fmadd_pd(
        reinterpret_cast<__m128d>(a), reinterpret_cast<__m128d>(b), reinterpret_cast<__m128d>(c)));
  } else if constexpr (L == 1) {
    return typename Vec<L>::d{__builtin_fma(a[0], b[0], c[0])};
  }
#endif
  return a * b + c;
}
inline vd madd(vd a, vd b, vd c) {
  return madd<W>(a, b, c);
}
inline vd madd(vd a, double b, vd c) {
  return madd<W>(a, splat<W>(b), c);
}
inline vd madd(vd a, vd b, double c) {
  return madd<W>(a, b, splat<W>(c));
}
// double(x) for lanes x < 2^53, exactly. AVX-512 DQ converts 64-bit integers; elsewhere the
// compiler would convert lane by lane (with branches for the sign), so the two 32-bit halves go
// into the mantissas of 2^84 and 2^52 instead and are subtracted out: every step is exact.
inline vd toDouble53(vu x) {
#if TIE_HAVE_AVX512
  return __builtin_convertvector(x, vd);
#else
  const vu lo = (x & 0xffffffffu) | 0x4330000000000000ULL;  // 2^52 + lo
  const vu hi = (x >> 32) | 0x4530000000000000ULL;          // 2^84 + hi 2^32
  return ((vd)hi - 0x1.00000001p84) + (vd)lo;
#endif
}

inline double madd(double a, double b, double c) {
#if TIE_HAVE_FMA
  return __builtin_fma(a, b, c);
#else
  return a * b + c;
#endif
}

}  // namespace tie::kernels::detail::TIE_ISA_NS::simd
