#pragma once
// Batched Algorithm 1: sample j of a batch is bit-identical to
// tie::TimeInformedSampler(library, bounds, n_s).sample(T, seed, first_index + j): the same
// RandomStream(seed, index) draws in the same order (t, then per attempt n normals by Box-Muller
// and one uniform for the radius, then the uniform fallback box), the same libm calls and the
// same rounding (Eigen's summation order for ||g||^2 and for q + L z is reproduced).
//
// Speed comes from not paying libm for attempts that certainly fail: every attempt is first
// evaluated with vectorised polynomial log / sincos / pow (SIMD over samples x normal pairs) and
// tested with rigorous error margins (bounding balls, state bounds, member ellipsoids); only an
// attempt that is not certainly rejected is recomputed exactly (libm, per lane) and decided
// exactly like the engine. A (t, T - t) grid pair whose sampled member is provably disjoint from a
// member of the other set (separating hyperplanes, with margins) cannot produce a sample: such
// samples go straight to the fallback draws. Samples are processed in groups; each uses its own
// counter-based stream, so results do not depend on the group, block or thread.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "tie/kernels/batch.hpp"
#include "tie/kernels/packed_library.hpp"
#include "tie/kernels/parallel.hpp"

namespace tie {
struct Box;
}

namespace tie::kernels {

class BatchedSampler {
 public:
  BatchedSampler(const PackedLibrary& library, const Box& state_bounds, int n_s);

  // Sample j of out is sample first_index + j of the seeded run. Returns the number of fallbacks
  // in the batch. Throws std::invalid_argument if out's states are not of the library's
  // dimension.
  std::size_t sample(double T, std::uint64_t seed, std::uint64_t first_index,
                     const SampleOutputView& out) const;
  std::size_t sampleParallel(double T, std::uint64_t seed, std::uint64_t first_index,
                             const SampleOutputView& out, tbb::task_arena* arena = nullptr) const;

  int attemptsPerSample() const { return n_s_; }
  const PackedLibrary& library() const { return *lib_; }

 private:
  const PackedLibrary* lib_;
  AlignedVector<double> lower_, upper_;
  int n_s_;
  // Lazily filled cache of (kf, kb) pairs whose attempts provably all fail (see detail.hpp).
  std::unique_ptr<std::atomic<std::uint8_t>[]> doomed_;
};

}  // namespace tie::kernels
