#pragma once
// Batched Alg. 1, the draws of a group of samples: each lane of a group holds one sample's stream;
// an attempt's uniforms (the normals' pairs and the radius) and the fallback box coordinates are
// read from Philox blocks drawn for W lanes at a time. Consecutive attempts share a block (the
// radius of attempt a and the first normals of a + 1): it stays cached per lane and is not
// redrawn. Both group drivers draw through these functions only, so the stream arithmetic is in
// one place.
#ifndef TIE_ISA_NS
#error "sampler_draws.hpp belongs to the ISA region: include it after isa_begin.hpp"
#endif

#include "philox_streams.hpp"
#include "sampler_slot.hpp"

namespace tie::kernels::detail::TIE_ISA_NS {

// Philox blocks one attempt touches at most: its pairs, its radius and, for odd n, the previous
// attempt's radius after the pair that straddles both, 2 npairs + 2 consecutive positions. The
// fallback's n box coordinates fit as well.
constexpr int blocksPerAttempt(int npairs) {
  return (2 * npairs + 4) / 4 + 1;
}

// The streams of a group's lanes and the Philox words drawn from them, lane-major (lane l of
// word w of a block at [w][l]). Lane l draws from stream streams[l] = first + j of its sample j.
template <int kBlocks>
struct GroupStreams {
  alignas(64) std::uint64_t streams[kGroup];
  alignas(64) std::uint64_t cached[4][kGroup];          // block cached_block of every lane
  alignas(64) std::uint64_t fresh[kBlocks][4][kGroup];  // the blocks of the current draw
  std::uint64_t cached_block = 0;

  // Lanes [0, m) get the streams first_stream + l; lanes up to the next multiple of W repeat the
  // last one (finite draws, never used). Draws block 0 (the draw of t: word 0) into the cache.
  void start(std::uint64_t seed, std::uint64_t first_stream, int m) {
    const int lanes = roundUp(m, simd::W);
    for (int l = 0; l < lanes; ++l) streams[l] = first_stream + std::uint64_t(std::min(l, m - 1));
    for (int off = 0; off < lanes; off += simd::W) {
      philoxLanes(seed, streams + off, 0, &cached[0][off], kGroup);
    }
    cached_block = 0;
  }
  // Lane `from`'s stream and cached block move to lane `to` (compaction of the drawing lanes).
  void move(int from, int to) {
    streams[to] = streams[from];
    for (int w = 0; w < 4; ++w) cached[w][to] = cached[w][from];
  }
};

inline constexpr std::uint64_t kLaneMask = (1ull << simd::W) - 1;  // the lanes of one vector

// The pairs attempt a draws: pair0 .. pair0 + npairs - 1 (normals 2q and 2q + 1 of pair q).
struct AttemptPairs {
  int pair0, npairs;
};

// Draws attempt a (dimension n; N = n at compile time, or 0) for every lane block that holds a
// lane of `lanes`: u1, u2 get RandomStream::uniformOpenZero / uniform of pair pair0 + pp at
// [pp * kGroup + lane], w the radius's uniform at [lane], exactly. The other lanes of those blocks
// draw too (finite values from their streams); other blocks are not written. Every lane must hold
// block cached_block; afterwards every lane of those blocks holds the new one.
template <int N, int kBlocks>
AttemptPairs drawAttempt(std::uint64_t seed, int a, int dimension, std::uint64_t lanes,
                         GroupStreams<kBlocks>& g, double* u1, double* u2, double* w) {
  using namespace simd;
  const int n = N > 0 ? N : dimension;
  const int pair0 = (a * n) / 2, npairs = (a * n + n - 1) / 2 - pair0 + 1;
  const std::uint64_t lo_pos = pairPos(std::uint64_t(pair0), n), hi_pos = radiusPos(a, n);
  const std::uint64_t b0 = lo_pos / 4 == g.cached_block ? g.cached_block + 1 : lo_pos / 4;
  const int nblocks = int(hi_pos / 4 + 1 - b0);  // blocks to draw, b0 .. hi_pos / 4
  const auto word = [&](std::uint64_t p, int off) {
    vu v;
    std::memcpy(&v, (p / 4 < b0 ? g.cached[p & 3] : g.fresh[p / 4 - b0][p & 3]) + off, sizeof v);
    return toDouble53(v >> 11);
  };
  for (int off = 0; off < kGroup; off += W) {
    if (((lanes >> off) & kLaneMask) == 0) continue;
    for (int k = 0; k < nblocks; ++k) {
      philoxLanes(seed, g.streams + off, b0 + std::uint64_t(k), &g.fresh[k][0][off], kGroup);
    }
    for (int pp = 0; pp < npairs; ++pp) {
      const std::uint64_t p = pairPos(std::uint64_t(pair0 + pp), n);
      store<W>(u1 + pp * kGroup + off, (word(p, off) + 1.0) * 0x1.0p-53);
      store<W>(u2 + pp * kGroup + off, word(p + 1, off) * 0x1.0p-53);
    }
    store<W>(w + off, word(hi_pos, off) * 0x1.0p-53);
    if (nblocks > 0) {
      for (int k = 0; k < 4; ++k) {
        std::memcpy(g.cached[k] + off, g.fresh[nblocks - 1][k] + off, W * sizeof(std::uint64_t));
      }
    }
  }
  g.cached_block = hi_pos / 4;
  return {pair0, npairs};
}

// Lines 14-15 for the samples in `lanes` (N as for drawAttempt): the uniform draw over the state
// bounds from the positions after all n_s attempts (TimeInformedSampler's sampleBox:
// lo + (hi - lo) u, not fused), written to out with fallback 1 and attempts n_s. Returns the number
// of samples drawn. Leaves the cache alone.
template <int N, int kBlocks>
std::size_t drawFallbacks(const Sampler& s, std::uint64_t seed, std::uint64_t first,
                          std::uint64_t lanes, GroupStreams<kBlocks>& g,
                          const SampleOutputView& out) {
  using simd::W;
  const int n = N > 0 ? N : s.n;
  const std::uint64_t box = fallbackPos(s.n_s, n), bb0 = box / 4;
  const int nbox = int((box + n - 1) / 4 - bb0 + 1);  // <= kBlocks (blocksPerAttempt)
  for (int off = 0; off < kGroup; off += W) {
    const std::uint64_t mine = (lanes >> off) & kLaneMask;
    if (mine == 0) continue;
    for (int k = 0; k < nbox; ++k) {
      philoxLanes(seed, g.streams + off, bb0 + std::uint64_t(k), &g.fresh[k][0][off], kGroup);
    }
    for (std::uint64_t left = mine; left; left &= left - 1) {
      const int l = off + __builtin_ctzll(left);
      const std::size_t j = std::size_t(g.streams[l] - first);
      double* xo = out.x().state(j);
      for (int c = 0; c < n; ++c) {
        const std::uint64_t p = box + std::uint64_t(c);
        xo[c] = s.lo[c] + (s.hi[c] - s.lo[c]) * toUniform(g.fresh[p / 4 - bb0][p & 3][l]);
      }
      out.fallback()[j] = 1;
      out.attempts()[j] = s.n_s;
      out.setCandidates(j, s.n_s);
    }
  }
  return std::size_t(__builtin_popcountll(lanes));
}

}  // namespace tie::kernels::detail::TIE_ISA_NS
