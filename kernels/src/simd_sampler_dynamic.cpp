// Batched Alg. 1, the group driver for any dimension n <= 64 whose rows are padded to a multiple
// of 8 (all but 2 and 4; the lane driver, simd_sampler_lanes.cpp, serves the fixed dimensions):
// the drawing samples are packed into the lowest lanes after every attempt, the draws and the
// vector approximations run over those lanes, and pass 1 (q + L z, the state bounds) runs sample by
// sample. A file of its own: the general path, with run-time n and its own pass 1. Compiled once
// per vector ISA (isa_begin.hpp).
#include "isa_prelude.hpp"

#include "isa_begin.hpp"

#include "sampler_attempt.hpp"
#include "sampler_draws.hpp"
#include "sampler_groups.hpp"
#include "simd_math.hpp"

namespace tie::kernels::detail::TIE_ISA_NS {

namespace {
std::uint64_t lowLanes(int count) {
  return count >= 64 ? ~0ull : (1ull << count) - 1;
}
}  // namespace

std::size_t groupRunDynamic(const Sampler& s, double T, std::uint64_t seed, std::uint64_t first,
                            std::size_t begin, std::size_t end, const SampleOutputView& out) {
  using namespace simd;
  const int n = s.n, P = s.P;
  Slot slots[kGroup];  // lane l holds the sample slots[l]
  GroupStreams<blocksPerAttempt(kMaxPairs)> streams;
  constexpr int kLanes = kGroup * kMaxPairs;  // pair pp of lane l at pp * kGroup + l
  // An attempt's draws (as in the lane driver): the Box-Muller uniforms of each pair and their
  // approximate normals (rho cos, rho sin), the radius's uniform and its approximate w^(1/n).
  alignas(64) double u_radial[kLanes], u_angle[kLanes], normal_cos[kLanes], normal_sin[kLanes];
  alignas(64) double u_radius[kGroup], radius[kGroup];
  alignas(64) double g[64] = {}, z[64] = {}, scratch[64] = {};
  alignas(64) double approx_points[kGroup * 64];  // P per lane
  unsigned char status[kGroup];                   // pass 1: 0 rejected, 1 go on, 2 exact only
  const int m = static_cast<int>(end - begin);
  streams.start(seed, first + begin, m);
  std::uint64_t doomed = 0, alone = 0;  // alone: done by sampleAlone (kAlone)
  std::size_t fallbacks = 0;
  for (int i = 0; i < m; ++i) {
    const SlotStart start =
        initSlot(s, T, begin + std::size_t(i), streams.cached[0][i], slots[i], out);
    if (start == kDoomed) doomed |= 1ull << i;  // every attempt fails: the fallback draws
    if (start == kAlone) {
      alone |= 1ull << i;
      fallbacks += sampleAlone(s.params, T, seed, first, begin + std::size_t(i), out);
    }
  }
  fallbacks += drawFallbacks<0>(s, seed, first, doomed, streams, out);
  // The lanes [0, nactive) hold the drawing samples, in sample order.
  int nactive = 0;
  const auto keep = [&](int lane) {
    if (lane != nactive) {
      slots[nactive] = slots[lane];
      streams.move(lane, nactive);
    }
    ++nactive;
  };
  for (int i = 0; i < m; ++i) {
    if ((((doomed | alone) >> i) & 1u) == 0) keep(i);
  }
  for (int a = 0; a < s.n_s && nactive > 0; ++a) {
    // Stage A: this attempt's draws of every drawing sample.
    const AttemptPairs pairs =
        drawAttempt<0>(seed, a, n, lowLanes(nactive), streams, u_radial, u_angle, u_radius);
    // Stage B: vectorised approximate normals and radii (the padding lanes drew finite values).
    const int padded_w = roundUp(nactive, W);
    for (int pp = 0; pp < pairs.npairs; ++pp) {
      const int o = pp * kGroup;
      boxMullerArrays(u_radial + o, u_angle + o, normal_cos + o, normal_sin + o,
                      std::size_t(padded_w));
    }
    rootArrays(u_radius, s.inv_n, radius, std::size_t(padded_w));
    // Stage C, pass 1: the approximate point and the state bounds.
    for (int ai = 0; ai < nactive; ++ai) {
      Slot& sl = slots[ai];
      for (int i = 0; i < n; ++i) {
        const int gi = a * n + i;
        const int lane = (gi / 2 - pairs.pair0) * kGroup + ai;
        g[i] = gi % 2 == 0 ? normal_cos[lane] : normal_sin[lane];
      }
      double* xs = approx_points + std::size_t(ai) * P;
      double norm2 = 0.0;
      for (int i = 0; i < n; ++i) norm2 += g[i] * g[i];
      if (!(norm2 > 1e-200)) {
        status[ai] = 2;  // the exact path decides (and detects g = 0)
        continue;
      }
      const double scale = radius[ai] / std::sqrt(norm2);
      for (int i = 0; i < n; ++i) z[i] = g[i] * scale;
      affineApprox(sl.sampled_center, sl.sampled_factor, z, n, P, xs);
      bool reject = false;
      for (int i = 0; i < n && !reject; ++i) {
        reject = xs[i] < s.lo[i] - sl.point_error || xs[i] > s.hi[i] + sl.point_error;
      }
      status[ai] = reject ? 0 : 1;
    }
    // Pass 2; the samples still drawing move down.
    const int drawing = nactive;
    nactive = 0;
    for (int ai = 0; ai < drawing; ++ai) {
      if (status[ai] != 0 &&
          decideAttempt<0>(s, slots[ai], a, ai, status[ai] == 1,
                           approx_points + std::size_t(ai) * P, u_radial, u_angle, u_radius[ai], T,
                           seed, first, out, fallbacks, scratch)) {
        continue;
      }
      keep(ai);
    }
  }
  // Lines 14-15 for the samples still drawing.
  return fallbacks + drawFallbacks<0>(s, seed, first, lowLanes(nactive), streams, out);
}

}  // namespace tie::kernels::detail::TIE_ISA_NS

#include "isa_end.hpp"
