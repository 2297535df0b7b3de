// Batched Alg. 1, the group driver for the compile-time (even) dimensions of
// TIE_FOR_EACH_FIXED_DIMENSION: the samples of a group keep their lane for every attempt, lane i =
// sample i, W lanes per vector; a lane block is skipped once none of its samples is drawing. Per
// sample, the sampled ellipsoid's centre and factor (lower triangle) and the centres of both sets
// are laid out by lane once per group, so every stage of an attempt (Philox, the uniforms,
// Box-Muller, the radius, q + L z, the state bounds, both bounding balls) is whole-vector work;
// only the survivors go on, one by one, to the member tests and the exact attempt
// (sampler_attempt.hpp). A file of its own: the fast path, with its own data layout; the dynamic
// driver (simd_sampler_dynamic.cpp) serves every other n. Compiled once per vector ISA
// (isa_begin.hpp).
#include "isa_prelude.hpp"

#include "isa_begin.hpp"

#include "sampler_attempt.hpp"
#include "sampler_draws.hpp"
#include "sampler_groups.hpp"
#include "simd_math.hpp"

namespace tie::kernels::detail::TIE_ISA_NS {

namespace {

using namespace simd;

// A group's lane-ordered data: [r][lane] is row (or entry) r of the sample in that lane.
template <int N>
struct LaneGroup {
  static constexpr int P = Dims<N>::P;
  static constexpr int kTriangle = N * (N + 1) / 2;  // entries of a lower-triangular factor
  static constexpr int kPairs = N / 2;               // normal pairs per attempt (N even)
  static constexpr int G = kGroup;
  // Per sample, from its slot: x = sampled_center + sampled_factor z is the sampled ellipsoid
  // (factor row-major lower triangle); the centres of the set sampled from ("source") and of the
  // other set; the bound on |x_approx - x| and both sets' squared bounding-ball radii, inflated
  // by it.
  alignas(64) double sampled_center[N][G], source_center[N][G], other_center[N][G];
  alignas(64) double sampled_factor[kTriangle][G];
  alignas(64) double point_error[G], other_ball2[G], source_ball2[G];
  // Per attempt: the Box-Muller uniforms of each pair (u_radial feeds sqrt(-2 log u), u_angle
  // 2 pi u), their approximate normals (rho cos, rho sin), the radius's uniform and its
  // approximate w^(1/n), and the approximate point.
  alignas(64) double u_radial[kPairs * G], u_angle[kPairs * G];
  alignas(64) double normal_cos[kPairs][G], normal_sin[kPairs][G];
  alignas(64) double u_radius[G], radius[G], approx_point[N][G];
  GroupStreams<blocksPerAttempt(kPairs)> streams;
  Slot slots[G];

  // Lane `from`'s sample and its lane-ordered data move to lane `to`.
  void move(int from, int to) {
    slots[to] = slots[from];
    for (int r = 0; r < N; ++r) {
      sampled_center[r][to] = sampled_center[r][from];
      source_center[r][to] = source_center[r][from];
      other_center[r][to] = other_center[r][from];
    }
    for (int e = 0; e < kTriangle; ++e) sampled_factor[e][to] = sampled_factor[e][from];
    point_error[to] = point_error[from];
    other_ball2[to] = other_ball2[from];
    source_ball2[to] = source_ball2[from];
    streams.move(from, to);
  }
  // Lane i holds no drawing sample: finite values that never pass.
  void clear(int i) {
    for (int r = 0; r < N; ++r) sampled_center[r][i] = source_center[r][i] = other_center[r][i] = 0;
    for (int e = 0; e < kTriangle; ++e) sampled_factor[e][i] = 0.0;
    point_error[i] = other_ball2[i] = source_ball2[i] = 0.0;
  }
  // Lane i gets the drawing sample of its slot.
  void load(int i, const PackedLibrary& lib) {
    const Slot& sl = slots[i];
    const PackedSets& source = sl.from_forward ? lib.forward() : lib.backward();
    const PackedSets& other = sl.from_forward ? lib.backward() : lib.forward();
    const double* q_source = source.centerOf(sl.src_k, P);
    const double* q_other = other.centerOf(sl.from_forward ? sl.kb : sl.kf, P);
    for (int r = 0; r < N; ++r) {
      sampled_center[r][i] = sl.sampled_center[r];
      source_center[r][i] = q_source[r];
      other_center[r][i] = q_other[r];
    }
    for (int j = 0, e = 0; j < N; ++j)
      for (int r = j; r < N; ++r, ++e) sampled_factor[e][i] = sl.sampled_factor[j * P + r];
    point_error[i] = sl.point_error;
    other_ball2[i] = sl.from_forward ? sl.backward_ball2 : sl.forward_ball2;
    source_ball2[i] = sl.from_forward ? sl.forward_ball2 : sl.backward_ball2;
  }
};

}  // namespace

template <int N>
std::size_t groupRunLanes(const Sampler& s, double T, std::uint64_t seed, std::uint64_t first,
                          std::size_t begin, std::size_t end, const SampleOutputView& out) {
  using LG = LaneGroup<N>;
  constexpr int P = LG::P, kPairs = LG::kPairs, G = LG::G;
  static_assert(N > 0 && N % 2 == 0 && G % W == 0 && G <= 64);
  thread_local LG lg;  // 60-90 KB: kept off the stack, reused by every group of the thread
  const int m = static_cast<int>(end - begin);
  const int nb = (m + W - 1) / W;  // lane blocks in use
  std::uint64_t active = 0, doomed = 0;
  std::size_t alone = 0;  // fallbacks among the samples done alone (kAlone)
  alignas(64) double point[P], scratch[64];
  lg.streams.start(seed, first + begin, m);
  for (int i = 0; i < nb * W; ++i) {
    if (i >= m) {  // padding lanes
      lg.clear(i);
      continue;
    }
    const SlotStart start =
        initSlot(s, T, begin + std::size_t(i), lg.streams.cached[0][i], lg.slots[i], out);
    if (start != kDraw) {
      lg.clear(i);
      if (start == kDoomed) doomed |= 1ull << i;  // every attempt fails: the fallback draws
      if (start == kAlone)
        alone += sampleAlone(s.params, T, seed, first, begin + std::size_t(i), out);
      continue;
    }
    active |= 1ull << i;
    lg.load(i, s.lib);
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
    drawAttempt<N>(seed, a, N, active, lg.streams, lg.u_radial, lg.u_angle, lg.u_radius);
    // Box-Muller and the radius over the live lanes at once (idle lanes hold finite uniforms).
    for (int pp = 0; pp < kPairs; ++pp) {
      boxMullerArrays(lg.u_radial + pp * G, lg.u_angle + pp * G, lg.normal_cos[pp],
                      lg.normal_sin[pp], std::size_t(nb_live * W));
    }
    rootArrays(lg.u_radius, s.inv_n, lg.radius, std::size_t(nb_live * W));
    std::uint64_t reject = 0, tiny = 0;
    for (int b = 0; b < nb_live; ++b) {
      if (((active >> (b * W)) & kLaneMask) == 0) continue;
      const int off = b * W;
      // Pass 1: the approximate point and its cheap tests, without early exits.
      vd g[N], norm2{};
      for (int i = 0; i < N; ++i) {
        g[i] = load<W>((i % 2 == 0 ? lg.normal_cos[i / 2] : lg.normal_sin[i / 2]) + off);
        norm2 = madd(g[i], g[i], norm2);
      }
      const vi small = ~(norm2 > 1e-200);  // also NaN, like the scalar test
      const vd scale = load<W>(lg.radius + off) / vsqrt(small ? splat<W>(1.0) : norm2);
      vd x[N];
      for (int r = 0; r < N; ++r) x[r] = load<W>(lg.sampled_center[r] + off);
      for (int j = 0, e = 0; j < N; ++j) {
        const vd zj = g[j] * scale;
        for (int r = j; r < N; ++r, ++e) x[r] = madd(load<W>(lg.sampled_factor[e] + off), zj, x[r]);
      }
      const vd err = load<W>(lg.point_error + off);
      vi outside = vi{};
      vd other2{}, source2{};  // squared distances to both centres
      for (int r = 0; r < N; ++r) {
        outside |= (x[r] < s.lo[r] - err) | (x[r] > s.hi[r] + err);
        const vd to_other = x[r] - load<W>(lg.other_center[r] + off);
        const vd to_source = x[r] - load<W>(lg.source_center[r] + off);
        other2 = madd(to_other, to_other, other2);
        source2 = madd(to_source, to_source, source2);
        store<W>(lg.approx_point[r] + off, x[r]);
      }
      const vi rej = outside | (other2 > load<W>(lg.other_ball2 + off)) |
                     (source2 > load<W>(lg.source_ball2 + off));
      reject |= std::uint64_t(bits<W>(rej)) << off;
      tiny |= std::uint64_t(bits<W>(small)) << off;
    }
    // Pass 2, survivors in lane order (each sample's outcome depends on its own stream only).
    for (std::uint64_t go = active & (~reject | tiny); go; go &= go - 1) {
      const int i = __builtin_ctzll(go);
      const bool approx = ((tiny >> i) & 1u) == 0;
      if (approx) {
        for (int r = 0; r < N; ++r) point[r] = lg.approx_point[r][i];
        for (int r = N; r < P; ++r) point[r] = 0.0;
      }
      if (decideAttempt<N>(s, lg.slots[i], a, i, approx, point, lg.u_radial, lg.u_angle,
                           lg.u_radius[i], T, seed, first, out, fallbacks, scratch)) {
        active &= ~(1ull << i);
      }
    }
  }
  // Lines 14-15 for the samples still drawing.
  return fallbacks + drawFallbacks<N>(s, seed, first, active, lg.streams, out);
}

#define TIE_GROUP_RUN_LANES(N)                                                                \
  template std::size_t groupRunLanes<N>(const Sampler&, double, std::uint64_t, std::uint64_t, \
                                        std::size_t, std::size_t, const SampleOutputView&);
TIE_FOR_EACH_FIXED_DIMENSION(TIE_GROUP_RUN_LANES)
#undef TIE_GROUP_RUN_LANES

}  // namespace tie::kernels::detail::TIE_ISA_NS

#include "isa_end.hpp"
