// Batched Alg. 1, the group driver for the compile-time (even) dimensions 2, 4, 6, 8, 10, 12: the
// samples of a group keep their lane for every attempt, lane i = sample i, W lanes per vector; a
// lane block is skipped once none of its samples is drawing. Per sample, the sampled member's
// centre and factor (lower triangle) and the other set's centre are laid out by lane once per
// group, so every stage of an attempt (Philox, the uniforms, Box-Muller, the radius, q + L z, the
// state bounds, both bounding balls) is whole-vector work; only the survivors go on, one by one, to
// the member tests and the exact attempt (sampler_attempt.hpp). A file of its own: the fast path,
// with its own data layout; the dynamic driver (simd_sampler_dynamic.cpp) serves every other n.
// Eigen-free; may be compiled for AVX-512.
#include "sampler_attempt.hpp"
#include "sampler_draws.hpp"
#include "sampler_groups.hpp"
#include "simd_math.hpp"

namespace tie::kernels::detail {
inline namespace TIE_KERNELS_ISA_NS {

namespace {

using namespace simd;

template <int N>
struct LaneGroup {
  static constexpr int P = Dims<N>::P, TRI = N * (N + 1) / 2, NP = N / 2, G = kGroup;
  // SQ + SL z: the sampled ellipsoid; SC, SO: centres of the source and the other set.
  alignas(64) double SQ[N][G], SC[N][G], SO[N][G], SL[TRI][G], DX[G], RO[G], RS[G];
  alignas(64) double U1[NP * G], U2[NP * G], GC[NP][G], GS[NP][G], WR[G], RR[G], XS[N][G];
  GroupStreams<blocksPerAttempt(NP)> streams;
  Slot slots[G];

  // Lane `from`'s sample and its lane-ordered data move to lane `to`.
  void move(int from, int to) {
    slots[to] = slots[from];
    for (int r = 0; r < N; ++r) SQ[r][to] = SQ[r][from], SC[r][to] = SC[r][from];
    for (int r = 0; r < N; ++r) SO[r][to] = SO[r][from];
    for (int t = 0; t < TRI; ++t) SL[t][to] = SL[t][from];
    DX[to] = DX[from], RO[to] = RO[from], RS[to] = RS[from];
    streams.move(from, to);
  }
};

}  // namespace

template <int N>
std::size_t groupRunLanes(const Sampler& s, double T, std::uint64_t seed, std::uint64_t first,
                          std::size_t begin, std::size_t end, const SampleOutputView& out) {
  using LG = LaneGroup<N>;
  constexpr int P = LG::P, NP = LG::NP, G = LG::G;
  static_assert(N > 0 && N % 2 == 0 && G % W == 0 && G <= 64);
  thread_local LG lg;  // 60-90 KB: kept off the stack, reused by every group of the thread
  const PackedLibrary& lib = s.lib;
  const int m = static_cast<int>(end - begin);
  const int nb = (m + W - 1) / W;  // lane blocks in use
  std::uint64_t active = 0, doomed = 0;
  std::size_t alone = 0;  // fallbacks among the samples done alone (kAlone)
  alignas(64) double xs[P], d[64];
  lg.streams.start(seed, first + begin, m);
  for (int i = 0; i < nb * W; ++i) {
    if (i >= m) {  // padding lanes: finite values, never active
      for (int r = 0; r < N; ++r) lg.SQ[r][i] = lg.SC[r][i] = lg.SO[r][i] = 0.0;
      for (int t = 0; t < LG::TRI; ++t) lg.SL[t][i] = 0.0;
      lg.DX[i] = lg.RO[i] = lg.RS[i] = 0.0;
      continue;
    }
    Slot& sl = lg.slots[i];
    const SlotStart start =
        initSlot(s, T, begin + std::size_t(i), lg.streams.cached[0][i], sl, out);
    if (start != kDraw) {
      for (int r = 0; r < N; ++r) lg.SQ[r][i] = lg.SC[r][i] = lg.SO[r][i] = 0.0;
      for (int t = 0; t < LG::TRI; ++t) lg.SL[t][i] = 0.0;
      lg.DX[i] = lg.RO[i] = lg.RS[i] = 0.0;
      if (start == kDoomed) doomed |= 1ull << i;  // every attempt fails: the fallback draws
      if (start == kAlone)
        alone += sampleAlone(s.params, T, seed, first, begin + std::size_t(i), out);
      continue;
    }
    active |= 1ull << i;
    const PackedSets& src = sl.from_forward ? lib.forward() : lib.backward();
    const PackedSets& oth = sl.from_forward ? lib.backward() : lib.forward();
    const double* qc = src.centerOf(sl.src_k, P);
    const double* qo = oth.centerOf(sl.from_forward ? sl.kb : sl.kf, P);
    for (int r = 0; r < N; ++r) lg.SQ[r][i] = sl.sq[r], lg.SC[r][i] = qc[r], lg.SO[r][i] = qo[r];
    for (int j = 0, t = 0; j < N; ++j)
      for (int r = j; r < N; ++r, ++t) lg.SL[t][i] = sl.sL[j * P + r];
    lg.DX[i] = sl.dx;
    lg.RO[i] = sl.from_forward ? sl.rB2 : sl.rF2;
    lg.RS[i] = sl.from_forward ? sl.rF2 : sl.rB2;
  }
  std::size_t fallbacks = alone + drawFallbacks<N>(s, seed, first, doomed, lg.streams, out);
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
        lg.move(i, dst);
        active = (active & ~(1ull << i)) | (1ull << dst);
      }
      nb_live = (count + W - 1) / W;
    }
    drawAttempt<N>(seed, a, N, active, lg.streams, lg.U1, lg.U2, lg.WR);
    // Box-Muller and the radius over the live lanes at once (idle lanes hold finite uniforms).
    for (int pp = 0; pp < NP; ++pp) {
      boxMullerArrays(lg.U1 + pp * G, lg.U2 + pp * G, lg.GC[pp], lg.GS[pp],
                      std::size_t(nb_live * W));
    }
    rootArrays(lg.WR, s.inv_n, lg.RR, std::size_t(nb_live * W));
    std::uint64_t reject = 0, tiny = 0;
    for (int b = 0; b < nb_live; ++b) {
      if (((active >> (b * W)) & kLaneMask) == 0) continue;
      const int off = b * W;
      // Pass 1: the approximate point and its cheap tests, without early exits.
      vd g[N], norm2{};
      for (int i = 0; i < N; ++i) {
        g[i] = load<W>((i % 2 == 0 ? lg.GC[i / 2] : lg.GS[i / 2]) + off);
        norm2 = madd(g[i], g[i], norm2);
      }
      const vi small = ~(norm2 > 1e-200);  // also NaN, like the scalar test
      const vd scale = load<W>(lg.RR + off) / vsqrt(small ? splat<W>(1.0) : norm2);
      vd x[N];
      for (int r = 0; r < N; ++r) x[r] = load<W>(lg.SQ[r] + off);
      for (int j = 0, t = 0; j < N; ++j) {
        const vd zj = g[j] * scale;
        for (int r = j; r < N; ++r, ++t) x[r] = madd(load<W>(lg.SL[t] + off), zj, x[r]);
      }
      const vd dx = load<W>(lg.DX + off);
      vi outside = vi{};
      vd so{}, ss{};
      for (int r = 0; r < N; ++r) {
        outside |= (x[r] < s.lo[r] - dx) | (x[r] > s.hi[r] + dx);
        const vd dvo = x[r] - load<W>(lg.SO[r] + off), dvs = x[r] - load<W>(lg.SC[r] + off);
        so = madd(dvo, dvo, so);
        ss = madd(dvs, dvs, ss);
        store<W>(lg.XS[r] + off, x[r]);
      }
      const vi rej = outside | (so > load<W>(lg.RO + off)) | (ss > load<W>(lg.RS + off));
      reject |= std::uint64_t(bits<W>(rej)) << off;
      tiny |= std::uint64_t(bits<W>(small)) << off;
    }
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
  // Lines 14-15 for the samples still drawing.
  return fallbacks + drawFallbacks<N>(s, seed, first, active, lg.streams, out);
}

template std::size_t groupRunLanes<2>(const Sampler&, double, std::uint64_t, std::uint64_t,
                                      std::size_t, std::size_t, const SampleOutputView&);
template std::size_t groupRunLanes<4>(const Sampler&, double, std::uint64_t, std::uint64_t,
                                      std::size_t, std::size_t, const SampleOutputView&);
template std::size_t groupRunLanes<6>(const Sampler&, double, std::uint64_t, std::uint64_t,
                                      std::size_t, std::size_t, const SampleOutputView&);
template std::size_t groupRunLanes<8>(const Sampler&, double, std::uint64_t, std::uint64_t,
                                      std::size_t, std::size_t, const SampleOutputView&);
template std::size_t groupRunLanes<10>(const Sampler&, double, std::uint64_t, std::uint64_t,
                                       std::size_t, std::size_t, const SampleOutputView&);
template std::size_t groupRunLanes<12>(const Sampler&, double, std::uint64_t, std::uint64_t,
                                       std::size_t, std::size_t, const SampleOutputView&);

}  // namespace TIE_KERNELS_ISA_NS
}  // namespace tie::kernels::detail
