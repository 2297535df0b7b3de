// Batched Algorithm 2, the hot loop (compiled once per vector ISA: isa_begin.hpp).
#include "isa_prelude.hpp"

#include "isa_begin.hpp"

#include "dimension_dispatch.hpp"
#include "isa_entries.hpp"
#include "simd_ellipsoid.hpp"

namespace tie::kernels::detail::TIE_ISA_NS {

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
  const PackedSets& backward = lib.backward();
  const std::size_t Kp = std::size_t(backward.padded_count);
  // Structure of arrays over the horizons k (lane = k): the centres, the half-widths of the
  // intersections' bounding boxes and member 0's inverse factor, row by row.
  const double* centers = backward.center_soa.data();
  const double* half_widths = backward.halfwidth_soa.data();
  const double* first_inv = backward.first_soa.data();
  const double thr_hi = lib.threshold() + lib.exactWindow();
  const double thr_lo = lib.threshold() - lib.exactWindow();
  vd offsets[64];  // x - centre, per coordinate, for the W horizons of the chunk
  int hint = -1;   // the member that rejected the previous candidate set is tested first
  // Horizons from the last one down: the verdict is an OR over k (any order gives the same
  // answer), and a state that can reach the goal in time is usually in the larger sets of the
  // longer horizons, so the scan tends to stop at the first survivor.
  for (int k0 = last / W * W; k0 >= 0; k0 -= W) {
    // Cheapest test first: squared distance to W consecutive centres at once.
    vd dist2{};
    vi in_box = vi{} - 1;
    for (int j = 0; j < n; ++j) {
      const vd diff = splat<W>(x[j]) - load<W>(centers + j * Kp + k0);
      offsets[j] = diff;
      dist2 = madd(diff, diff, dist2);
      const vd abs_diff = (vd)((vi)diff & 0x7fffffffffffffffLL);
      in_box &= abs_diff <= load<W>(half_widths + j * Kp + k0);
    }
    const int lanes = std::min(W, last - k0 + 1);
    const unsigned valid = lanes >= 32 ? ~0u : (1u << lanes) - 1u;
    if (bits<W>(dist2 <= load<W>(backward.inner2.data() + k0)) & valid) return true;
    // Survivors: inside the tightest bounding ball and the intersection's bounding box.
    unsigned candidates = bits<W>((dist2 <= load<W>(backward.outer2.data() + k0)) & in_box) & valid;
    if (!candidates) continue;
    // Member 0 for the W horizons at once (full precision): most survivors stop here.
    vd d2_first{};
    for (int i = 0, e = 0; i < n; ++i) {
      vd y{};
      for (int j = 0; j <= i; ++j, ++e) y = madd(load<W>(first_inv + e * Kp + k0), offsets[j], y);
      d2_first = madd(y, y, d2_first);
    }
    // Inside member 0 shrunk to fit in every member: inside the set, no member test needed.
    if (bits<W>(d2_first <= load<W>(backward.first_inner2.data() + k0)) & valid) return true;
    candidates &= ~bits<W>(d2_first > thr_hi);
    // Member 0 undecided (within the exactness window): the full test redoes it.
    const unsigned near_first = bits<W>(d2_first >= thr_lo);
    while (candidates) {
      const int l = 31 - __builtin_clz(candidates);
      candidates &= ~(1u << l);
      const int skip = (near_first >> l) & 1u ? -1 : 0;
      if (setContains<N>(lib, false, k0 + l, x, d, skip, &hint)) return true;
    }
  }
  return false;
}

}  // namespace

void inclusionRange(const PackedLibrary& lib, const StatesView& states,
                    std::span<const double> cost_to_come, double T, std::size_t begin,
                    std::size_t end, std::span<std::uint8_t> keep) {
  withDimension(lib, [&](auto dim) {
    alignas(64) double scratch[64];
    for (std::size_t i = begin; i < end; ++i) {
      keep[i] = includeOne<dim.value>(lib, states.state(i), cost_to_come[i], T, scratch) ? 1 : 0;
    }
  });
}

}  // namespace tie::kernels::detail::TIE_ISA_NS

#include "isa_end.hpp"
