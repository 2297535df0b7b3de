#pragma once
// The batched time-informed samplers: sample j of a batch is bit-identical to the engine's scalar
// reference for sample first_index + j of the seeded run (x, t, fallback, attempts, candidates):
//   paper + member: tie::TimeInformedSampler(library, bounds, n_s).sample(T, seed, i),
//   paper + fused:  TimeInformedSampler(library, bounds, n_s, ProposalKind::fused),
//   uniform:        tie::UniformTimeInformedSampler(library, bounds, proposal, max_candidates),
// the same RandomStream(seed, index) draws in the same order, the same libm calls and the same
// rounding (Eigen's own reductions and matrix-vector products on the kernels' arrays).
//
// paper + member (Alg. 1 as the paper): speed comes from not paying libm for attempts that
// certainly fail: every attempt is first evaluated with vectorised polynomial log / sincos / pow
// (SIMD over samples x normal pairs) and tested with rigorous error margins (bounding balls, state
// bounds, member ellipsoids); only an attempt that is not certainly rejected is recomputed exactly
// (libm, per lane) and decided exactly like the engine. A (t, T - t) grid pair whose sampled
// member is provably disjoint from a member of the other set (separating hyperplanes, with
// margins) cannot produce a sample: such samples go straight to the fallback draws.
//
// paper + fused and uniform draw from the pairs' proposals of the engine's ProposalCache (the
// same regions as the references), packed into a table per T that is built before the parallel
// phase (its fused proposals in parallel for sampleParallel; the last T's table is kept), sample by
// sample: each candidate exactly as the engine draws it, tested on the packed library (bounding
// balls, then members, the engine deciding near a boundary). The uniform sampler's first-pair rule
// tests a candidate against the earlier pairs of S(T) W at a time, structure of arrays over the
// pairs (kernels/src/sampler_coverage.hpp). Samples use their own counter-based streams, so results
// do not depend on the group, block or thread.
#include <cstddef>
#include <cstdint>
#include <memory>

#include "tie/kernels/batch.hpp"
#include "tie/kernels/packed_library.hpp"
#include "tie/kernels/parallel.hpp"

namespace tie {
struct Box;
struct SamplerOptions;
}  // namespace tie

namespace tie::kernels {

class BatchedSampler {
 public:
  // The paper's sampler with the member proposal.
  BatchedSampler(const PackedLibrary& library, const Box& state_bounds, int n_s);
  // Any sampler and proposal (options.n_s for paper, options.max_candidates for uniform).
  // Throws std::invalid_argument for bounds of another dimension, n_s < 0 or
  // max_candidates < 0.
  BatchedSampler(const PackedLibrary& library, const Box& state_bounds,
                 const SamplerOptions& options);
  ~BatchedSampler();
  BatchedSampler(BatchedSampler&&) noexcept;
  BatchedSampler& operator=(BatchedSampler&&) noexcept;

  // Sample j of out is sample first_index + j of the seeded run. Returns the number of fallbacks
  // in the batch. Throws std::invalid_argument if out's states are not of the library's
  // dimension. Safe to call from several threads at once.
  std::size_t sample(double T, std::uint64_t seed, std::uint64_t first_index,
                     const SampleOutputView& out) const;
  std::size_t sampleParallel(double T, std::uint64_t seed, std::uint64_t first_index,
                             const SampleOutputView& out, tbb::task_arena* arena = nullptr) const;

  const SamplerOptions& options() const;
  int attemptsPerSample() const;  // n_s
  const PackedLibrary& library() const { return *lib_; }

 private:
  struct Impl;
  const PackedLibrary* lib_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tie::kernels
