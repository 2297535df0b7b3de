// The batched samplers whose candidates come from a table of proposals (sampler_proposals.hpp):
// the paper's Alg. 1 with fused proposals (TimeInformedSampler with ProposalKind::fused) and the
// exactly uniform sampler (UniformTimeInformedSampler), sample by sample, each from its own
// stream (sample_stream.hpp), so that the result is a function of (T, seed, index) only. Every
// candidate is drawn exactly as the engine draws it (the same stream words, libm calls and Eigen
// reductions); its tests run on the packed library: the state bounds, the bounding balls, the
// members of both sets (setContains: the engine decides near a boundary) and, for the uniform
// sampler, the SIMD scan over the earlier pairs (sampler_coverage.hpp). Compiled once per vector
// ISA (isa_begin.hpp).
#include "isa_prelude.hpp"

#include "isa_begin.hpp"

#include "dimension_dispatch.hpp"
#include "isa_entries.hpp"
#include "sample_stream.hpp"
#include "sampler_coverage.hpp"
#include "sampler_slot.hpp"
#include "simd_ellipsoid.hpp"

namespace tie::kernels::detail::TIE_ISA_NS {

namespace {

using namespace simd;

struct Context {
  const SamplerParams& p;
  const PackedLibrary& lib;
  int n, P;
  double inv_n;
};

// Proposal::draw: z uniform in the unit ball (sampleUnitBall), x = q + L z; or uniform in the box.
void draw(const Context& c, const PackedProposal& prop, SampleStream& rng, double* x, double* z) {
  const int n = c.n;
  if (prop.shape == PackedProposal::kBox) {
    for (int i = 0; i < n; ++i) x[i] = prop.lo[i] + (prop.hi[i] - prop.lo[i]) * rng.uniform();
    return;
  }
  double norm2 = 0.0;
  do {  // sampleUnitBall redraws a zero direction
    for (int i = 0; i < n; ++i) z[i] = rng.normal();
    norm2 = eigenSquaredNorm(z, n);
  } while (norm2 == 0.0);
  const double scale = scaleToBall(rng.uniform(), c.inv_n, norm2);
  for (int i = 0; i < n; ++i) z[i] *= scale;
  exactAffine(prop.q, prop.L, n, c.P, z, x);
}

// ProposalCache::accepts: x in the state bounds and in F_kf ∩ B_kb (the sampled member of a
// member proposal excepted). The bounding balls reject first (sound: inflated by the window).
template <int N>
bool accepts(const Context& c, const PackedProposal& prop, const double* x, double* d, int* hints) {
  const int n = N > 0 ? N : c.n;
  for (int i = 0; i < n; ++i) {
    if (!(x[i] >= c.p.lower[i] && x[i] <= c.p.upper[i])) return false;  // Box::contains
  }
  for (int side = 0; side < 2; ++side) {
    const bool forward = side == 0;
    const int k = forward ? prop.kf : prop.kb;
    const PackedSets& S = forward ? c.lib.forward() : c.lib.backward();
    const double* q = S.centerOf(k, c.P);
    double dist2 = 0.0;
    for (int j = 0; j < n; ++j) dist2 = madd(x[j] - q[j], x[j] - q[j], dist2);
    if (dist2 > S.outer2[std::size_t(k)]) return false;
  }
  const int skip_f = prop.skip_forward ? prop.skip : -1;
  const int skip_b = prop.skip_forward ? -1 : prop.skip;
  return setContains<N>(c.lib, true, prop.kf, x, d, skip_f, &hints[0]) &&
         setContains<N>(c.lib, false, prop.kb, x, d, skip_b, &hints[1]);
}

// Lines 14-15: the uniform draw over the state bounds (sampleBox).
void fallbackBox(const Context& c, SampleStream& rng, double* x) {
  for (int i = 0; i < c.n; ++i) x[i] = c.p.lower[i] + (c.p.upper[i] - c.p.lower[i]) * rng.uniform();
}

// UniformPairTable::draw: the first pair whose cumulative weight exceeds u * total.
int drawPair(const ProposalTable& tab, double u) {
  const double target = u * tab.cumulative.back();
  int lo = 0, hi = int(tab.cumulative.size());  // upper_bound over [lo, hi)
  while (lo < hi) {
    const int mid = lo + (hi - lo) / 2;
    if (target < tab.cumulative[std::size_t(mid)]) {
      hi = mid;
    } else {
      lo = mid + 1;
    }
  }
  return lo == int(tab.cumulative.size()) ? lo - 1 : lo;
}

// TimeInformedSampler::sample with fused proposals. Returns 1 for a fallback.
template <int N>
int paperFused(const Context& c, double T, SampleStream& rng, std::size_t j,
               const SampleOutputView& out, double* d, double* z) {
  const SamplerParams& p = c.p;
  const int last = c.lib.lastIndex();
  const double t = 0.0 + (T - 0.0) * rng.uniform();
  const int kf = std::clamp(nearestStep(t / c.lib.delta()), 0, last);
  const int kb = std::clamp(nearestStep((T - t) / c.lib.delta()), 0, last);
  const PackedProposal& prop = paperProposal(p, kf, kb);
  double* x = out.x().state(j);
  out.t()[j] = t;
  int hints[2] = {-1, -1};
  if (prop.shape != PackedProposal::kEmpty) {
    for (int a = 1; a <= p.n_s; ++a) {
      draw(c, prop, rng, x, z);
      if (accepts<N>(c, prop, x, d, hints)) {
        out.fallback()[j] = 0;
        out.attempts()[j] = a;
        out.setCandidates(j, a);
        return 0;
      }
    }
  }
  fallbackBox(c, rng, x);
  out.fallback()[j] = 1;
  out.attempts()[j] = p.n_s;
  out.setCandidates(j, prop.shape == PackedProposal::kEmpty ? 0 : p.n_s);
  return 1;
}

// UniformTimeInformedSampler::sample. Returns 1 for a fallback.
template <int N>
int uniform(const Context& c, double T, SampleStream& rng, std::size_t j,
            const SampleOutputView& out, double* d, double* z) {
  const ProposalTable& tab = *c.p.table;
  double* x = out.x().state(j);
  int hints[2] = {-1, -1};
  int candidates = 0;
  if (!tab.empty()) {
    for (int a = 1; a <= c.p.max_candidates; ++a) {
      const int q = drawPair(tab, rng.uniform());
      const PackedProposal& prop = tab.pairs[std::size_t(q)];
      draw(c, prop, rng, x, z);
      ++candidates;
      if (accepts<N>(c, prop, x, d, hints) && !coveredBefore<N>(c.lib, tab, x, q, d)) {
        out.t()[j] = tab.t_mid[std::size_t(q)];
        out.fallback()[j] = 0;
        out.attempts()[j] = a;
        out.setCandidates(j, candidates);
        return 0;
      }
    }
    uniformGuardReached(c.p, T);  // an error, not a sample
  }
  fallbackBox(c, rng, x);  // S(T) is empty: lines 14-15
  out.t()[j] = 0.5 * T;
  out.fallback()[j] = 1;
  out.attempts()[j] = candidates;
  out.setCandidates(j, candidates);
  return 1;
}

template <int N>
std::size_t sequentialImpl(const Context& c, double T, std::uint64_t seed, std::uint64_t first,
                           std::size_t begin, std::size_t end, const SampleOutputView& out) {
  alignas(64) double d[64], z[64];
  std::size_t fallbacks = 0;
  for (std::size_t j = begin; j < end; ++j) {
    SampleStream rng(seed, first + j);
    fallbacks +=
        std::size_t(c.p.mode == SamplerMode::uniform ? uniform<N>(c, T, rng, j, out, d, z)
                                                     : paperFused<N>(c, T, rng, j, out, d, z));
  }
  return fallbacks;
}

}  // namespace

std::size_t sampleAlone(const SamplerParams& p, double T, std::uint64_t seed, std::uint64_t first,
                        std::size_t j, const SampleOutputView& out) {
  return sequentialRange(p, T, seed, first, j, j + 1, out);
}

std::size_t sequentialRange(const SamplerParams& p, double T, std::uint64_t seed,
                            std::uint64_t first, std::size_t begin, std::size_t end,
                            const SampleOutputView& out) {
  const PackedLibrary& lib = *p.lib;
  const Context c{p, lib, lib.dimension(), lib.paddedDimension(),
                  1.0 / static_cast<double>(lib.dimension())};
  return withDimension(
      lib, [&](auto dim) { return sequentialImpl<dim.value>(c, T, seed, first, begin, end, out); });
}

}  // namespace tie::kernels::detail::TIE_ISA_NS

#include "isa_end.hpp"
