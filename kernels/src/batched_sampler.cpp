#include "tie/kernels/batched_sampler.hpp"

#include <atomic>
#include <stdexcept>

#include "detail.hpp"
#include "tie/engine/problem.hpp"

namespace tie::kernels {

BatchedSampler::BatchedSampler(const PackedLibrary& library, const Box& state_bounds, int n_s)
    : lib_(&library), n_s_(n_s) {
  const int n = library.dimension();
  if (state_bounds.lower.size() != n || state_bounds.upper.size() != n) {
    throw std::invalid_argument("BatchedSampler: state bounds do not match the library dimension");
  }
  if (n_s < 0) throw std::invalid_argument("BatchedSampler: n_s must be >= 0");
  // Padded to the kernels' row count; padding lanes never fail a bounds test.
  lower_.assign(library.paddedDimension(), -1e300);
  upper_.assign(library.paddedDimension(), 1e300);
  for (int i = 0; i < n; ++i) lower_[i] = state_bounds.lower[i], upper_[i] = state_bounds.upper[i];
  const std::size_t pairs = std::size_t(library.lastIndex() + 1) * (library.lastIndex() + 1);
  doomed_ = std::make_unique<std::atomic<std::uint8_t>[]>(pairs);
  for (std::size_t i = 0; i < pairs; ++i) doomed_[i].store(0, std::memory_order_relaxed);
}

std::size_t BatchedSampler::sample(double T, std::uint64_t seed, std::uint64_t first_index,
                                   const SampleOutputView& out) const {
  detail::checkDimension("BatchedSampler", out.x(), *lib_);
  const detail::SamplerParams p{lib_, lower_.data(), upper_.data(), n_s_, doomed_.get()};
  return detail::samplerRange(p, T, seed, first_index, 0, out.count(), out);
}

std::size_t BatchedSampler::sampleParallel(double T, std::uint64_t seed, std::uint64_t first_index,
                                           const SampleOutputView& out,
                                           tbb::task_arena* arena) const {
  detail::checkDimension("BatchedSampler", out.x(), *lib_);
  const detail::SamplerParams p{lib_, lower_.data(), upper_.data(), n_s_, doomed_.get()};
  std::atomic<std::size_t> fallbacks{0};
  forEachBlock(out.count(), arena, [&](std::size_t begin, std::size_t end) {
    fallbacks.fetch_add(detail::samplerRange(p, T, seed, first_index, begin, end, out),
                        std::memory_order_relaxed);
  });
  return fallbacks.load();
}

}  // namespace tie::kernels
