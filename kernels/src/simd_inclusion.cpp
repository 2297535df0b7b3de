// Batched Algorithm 2, the hot loop (Eigen-free; may be compiled for AVX-512).
#include <cmath>

#include "simd_ellipsoid.hpp"

namespace tie::kernels::detail {

namespace {

using namespace simd;

template <int N>
bool includeOne(const PackedLibrary& lib, const double* x, double t, double T, double* d) {
  if (t > T) return false;  // line 2
  // Exactly VertexInclusion::horizonRange (sound grid): k = 0 .. ceil((T - t)/delta).
  // Compared as doubles: a horizon beyond int range must not wrap to a negative index.
  const double steps = std::ceil((T - t) / lib.delta());
  if (!(steps <= double(lib.lastIndex()))) return true;  // untestable horizons: keep (sound)
  const int last = static_cast<int>(steps);
  const int n = N > 0 ? N : lib.dimension();
  const PackedSets& B = lib.backward();
  const std::size_t Kp = std::size_t(B.padded_count);
  const double* cs = B.center_soa.data();
  const double* hw = B.halfwidth_soa.data();
  const double* fs = B.first_soa.data();
  const double thr_hi = lib.threshold() + lib.exactWindow();
  const double thr_lo = lib.threshold() - lib.exactWindow();
  vd dv[64];
  int hint = -1;  // the member that rejected the previous candidate set is tested first
  // Horizons from the last one down: the verdict is an OR over k (any order gives the same
  // answer), and a state that can reach the goal in time is usually in the larger sets of the
  // longer horizons, so the scan tends to stop at the first survivor.
  for (int k0 = last / W * W; k0 >= 0; k0 -= W) {
    // Cheapest test first: squared distance to W consecutive centres at once.
    vd dist2{};
    vi inbox = vi{} - 1;
    for (int j = 0; j < n; ++j) {
      const vd diff = splat<W>(x[j]) - load<W>(cs + j * Kp + k0);
      dv[j] = diff;
      dist2 = madd(diff, diff, dist2);
      const vd adiff = (vd)((vi)diff & 0x7fffffffffffffffLL);
      inbox &= adiff <= load<W>(hw + j * Kp + k0);
    }
    const int lanes = std::min(W, last - k0 + 1);
    const unsigned valid = lanes >= 32 ? ~0u : (1u << lanes) - 1u;
    if (bits<W>(dist2 <= load<W>(B.inner2.data() + k0)) & valid) return true;
    // Survivors: inside the tightest bounding ball and the intersection's bounding box.
    unsigned cand = bits<W>((dist2 <= load<W>(B.outer2.data() + k0)) & inbox) & valid;
    if (!cand) continue;
    // Member 0 for the W horizons at once (full precision): most survivors stop here.
    vd s0{};
    for (int i = 0, t = 0; i < n; ++i) {
      vd y{};
      for (int j = 0; j <= i; ++j, ++t) y = madd(load<W>(fs + t * Kp + k0), dv[j], y);
      s0 = madd(y, y, s0);
    }
    cand &= ~bits<W>(s0 > thr_hi);
    const unsigned near0 = bits<W>(s0 >= thr_lo);  // member 0 undecided: the full test redoes it
    while (cand) {
      const int l = 31 - __builtin_clz(cand);
      cand &= ~(1u << l);
      const int skip = (near0 >> l) & 1u ? -1 : 0;
      if (setContains<N>(lib, false, k0 + l, x, d, skip, &hint)) return true;
    }
  }
  return false;
}

template <int N>
void inclusionImpl(const PackedLibrary& lib, const StatesView& states, std::span<const double> t,
                   double T, std::size_t begin, std::size_t end, std::span<std::uint8_t> keep) {
  alignas(64) double d[64];
  for (std::size_t i = begin; i < end; ++i) {
    keep[i] = includeOne<N>(lib, states.state(i), t[i], T, d) ? 1 : 0;
  }
}

}  // namespace

void inclusionRange(const PackedLibrary& lib, const StatesView& states, std::span<const double> t,
                    double T, std::size_t begin, std::size_t end, std::span<std::uint8_t> keep) {
  switch (dispatchedDimension(lib)) {
    case 2:
      return inclusionImpl<2>(lib, states, t, T, begin, end, keep);
    case 4:
      return inclusionImpl<4>(lib, states, t, T, begin, end, keep);
    case 6:
      return inclusionImpl<6>(lib, states, t, T, begin, end, keep);
    case 8:
      return inclusionImpl<8>(lib, states, t, T, begin, end, keep);
    case 10:
      return inclusionImpl<10>(lib, states, t, T, begin, end, keep);
    case 12:
      return inclusionImpl<12>(lib, states, t, T, begin, end, keep);
    default:
      return inclusionImpl<0>(lib, states, t, T, begin, end, keep);
  }
}

}  // namespace tie::kernels::detail
