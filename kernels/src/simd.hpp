#pragma once
// Minimal portable SIMD layer over GCC/Clang vector extensions, for the Eigen-free kernel sources.
// W doubles per register: 8 with AVX-512, 4 with AVX2, 1 when TIE_KERNELS_SIMD=0 (plain loops).
#include <cstdint>
#include <cstring>

#if TIE_KERNELS_SIMD && (defined(__AVX512F__) || defined(__AVX2__))
#include <immintrin.h>
#endif

namespace tie::kernels::simd {

#if TIE_KERNELS_SIMD && defined(__AVX512F__)
inline constexpr int W = 8;
#elif TIE_KERNELS_SIMD && defined(__AVX2__)
inline constexpr int W = 4;
#else
inline constexpr int W = 1;
#endif

template <int L>
struct Vec {
  typedef double d __attribute__((vector_size(8 * L)));
  typedef std::int64_t i __attribute__((vector_size(8 * L)));
};
using vd = Vec<W>::d;
using vi = Vec<W>::i;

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
#if TIE_KERNELS_SIMD && defined(__AVX2__)
  } else if constexpr (L == 4) {
    const __m256d x = reinterpret_cast<__m256d>(v);
    const __m128d h = _mm_add_pd(_mm256_castpd256_pd128(x), _mm256_extractf128_pd(x, 1));
    return _mm_cvtsd_f64(_mm_add_sd(h, _mm_unpackhi_pd(h, h)));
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
// Bit l set iff lane l of the comparison result m is true.
template <int L>
inline unsigned bits(typename Vec<L>::i m) {
#if TIE_KERNELS_SIMD && defined(__AVX512F__)
  if constexpr (L == 8) return _mm512_movepi64_mask(reinterpret_cast<__m512i>(m));
#endif
#if TIE_KERNELS_SIMD && defined(__AVX2__)
  if constexpr (L == 4) return unsigned(_mm256_movemask_pd(reinterpret_cast<__m256d>(m)));
  if constexpr (L == 2) return unsigned(_mm_movemask_pd(reinterpret_cast<__m128d>(m)));
#endif
  unsigned r = 0;
  for (int l = 0; l < L; ++l) r |= unsigned(m[l] != 0) << l;
  return r;
}
template <int L>
inline typename Vec<L>::d select(typename Vec<L>::i m, typename Vec<L>::d a, typename Vec<L>::d b) {
  return m ? a : b;
}

}  // namespace tie::kernels::simd
