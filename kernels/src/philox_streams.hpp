#pragma once
// The random streams of batched Alg. 1: where each draw of a sample sits in its RandomStream, and
// Philox4x64-10 evaluated for W streams at once. A file of its own because it is the one place
// that must match the engine's RandomStream bit for bit (the sampler's arithmetic only consumes
// words).
//
// Stream layout of sample `index` (RandomStream(seed, index), position p = Philox4x64 block p / 4,
// word p % 4), with n the dimension and normals numbered g = 0, 1, ... across attempts:
//   p = 0                                   t = T * uniform
//   pair q (normals 2q, 2q + 1):            p = 1 + 2q + floor(2q / n)  (uniformOpenZero, uniform)
//   radius of attempt a (0-based):          p = 1 + 2 ceil((a + 1) n / 2) + a
//   fallback box coordinate i:              p = 1 + 2 ceil(n_s n / 2) + n_s + i
// (RandomStream::normal keeps the second value of a pair as a spare, so for odd n a pair straddles
// two attempts; the formulas cover that.) Any attempt can therefore be evaluated on its own.
#ifndef TIE_ISA_NS
#error "philox_streams.hpp belongs to the ISA region: include it after isa_begin.hpp"
#endif

#include "simd.hpp"

namespace tie::kernels::detail::TIE_ISA_NS {

inline std::uint64_t pairPos(std::uint64_t q, int n) {
  return 1 + 2 * q + (2 * q) / n;
}
inline std::uint64_t radiusPos(int a, int n) {
  return 1 + 2 * ((std::uint64_t(a + 1) * n + 1) / 2) + std::uint64_t(a);
}
// Position of the first fallback box coordinate (after every draw of the n_s attempts).
inline std::uint64_t fallbackPos(int n_s, int n) {
  return 1 + 2 * ((std::uint64_t(n_s) * n + 1) / 2) + std::uint64_t(n_s);
}

// RandomStream::uniform and uniformOpenZero of one word, exactly.
inline double toUniform(std::uint64_t u) {
  return static_cast<double>(u >> 11) * 0x1.0p-53;
}
inline double toOpenZero(std::uint64_t u) {
  return (static_cast<double>(u >> 11) + 1.0) * 0x1.0p-53;
}

// a * b: the low 64 bits returned, the high 64 bits in hi.
inline std::uint64_t mulhilo(std::uint64_t a, std::uint64_t b, std::uint64_t& hi) {
  const unsigned __int128 p = static_cast<unsigned __int128>(a) * b;
  hi = static_cast<std::uint64_t>(p >> 64);
  return static_cast<std::uint64_t>(p);
}

// Block `block` of one stream (seed, stream), words in out[0 .. 4): exactly r123::Philox4x64-10,
// which RandomStream uses (128-bit products).
inline void philoxBlock(std::uint64_t seed, std::uint64_t stream, std::uint64_t block,
                        std::uint64_t* out) {
  std::uint64_t c0 = block, c1 = 0, c2 = 0, c3 = 0, k0 = seed, k1 = stream;
  for (int r = 0; r < 10; ++r) {
    if (r > 0) {
      k0 += 0x9E3779B97F4A7C15ULL;
      k1 += 0xBB67AE8584CAA73BULL;
    }
    std::uint64_t hi0, hi1;
    const std::uint64_t lo0 = mulhilo(c0, 0xD2E7470EE14C6C93ULL, hi0);
    const std::uint64_t lo1 = mulhilo(c2, 0xCA5A826395121157ULL, hi1);
    c0 = hi1 ^ c1 ^ k0;
    c1 = lo1;
    c2 = hi0 ^ c3 ^ k1;
    c3 = lo0;
  }
  out[0] = c0, out[1] = c1, out[2] = c2, out[3] = c3;
}

#if TIE_HAVE_AVX512
using simd::vu;

// Lane-wise (a mod 2^32) * (b mod 2^32), the full 64-bit product.
inline vu mul32(vu a, vu b) {
  // maskz form: GCC 12 warns about _mm512_undefined_epi32 inside _mm512_mul_epu32
  return reinterpret_cast<vu>(_mm512_maskz_mul_epu32(__mmask8(0xff), reinterpret_cast<__m512i>(a),
                                                     reinterpret_cast<__m512i>(b)));
}

// Lane-wise a * b: the low 64 bits returned, the high 64 bits in hi, from the four products of
// 32-bit halves (the low word from the same products: no 64-bit multiply).
inline vu mulhilo(vu a, std::uint64_t b, vu& hi) {
  const vu bl = vu{} + (b & 0xffffffffu), bh = vu{} + (b >> 32), ah = a >> 32;
  const vu ll = mul32(a, bl), lh = mul32(a, bh), hl = mul32(ah, bl), hh = mul32(ah, bh);
  const vu mid = (ll >> 32) + (lh & 0xffffffffu) + (hl & 0xffffffffu);
  hi = hh + (lh >> 32) + (hl >> 32) + (mid >> 32);
  return ll + ((lh + hl) << 32);
}

// philoxBlock for W streams at once: counters {c0, 0, 0, 0} under keys {seed, k1}, lane by lane.
inline void philoxVec(std::uint64_t seed, vu c0, vu k1, vu& o0, vu& o1, vu& o2, vu& o3) {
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
#endif

// Block `block` of the W streams streams[0 .. W): word w of lane l at dst[w * word_stride + l].
// With AVX-512 the W streams go through one vector Philox; elsewhere stream by stream: without a
// 64 x 64-bit vector multiply, the 128-bit products from 32-bit halves cost more than the
// scalar mulx per stream (measured on Zen 5, ns per stream and block: scalar 8.9, vector AVX2
// 17.0, SSE2 37.0, AVX-512 7.4).
inline void philoxLanes(std::uint64_t seed, const std::uint64_t* streams, std::uint64_t block,
                        std::uint64_t* dst, std::size_t word_stride) {
#if TIE_HAVE_AVX512
  vu k1, o[4];
  std::memcpy(&k1, streams, sizeof k1);
  philoxVec(seed, vu{} + block, k1, o[0], o[1], o[2], o[3]);
  for (int w = 0; w < 4; ++w) std::memcpy(dst + w * word_stride, &o[w], sizeof o[w]);
#else
  for (int l = 0; l < simd::W; ++l) {
    std::uint64_t words[4];
    philoxBlock(seed, streams[l], block, words);
    for (int w = 0; w < 4; ++w) dst[w * word_stride + std::size_t(l)] = words[w];
  }
#endif
}

}  // namespace tie::kernels::detail::TIE_ISA_NS
