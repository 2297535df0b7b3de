// Alg. 1 through the batched kernels (see the header). The kernels and their buffers are private
// to this file.
#include "tie/planners/time_informed_sampling.hpp"

#include <vector>

#include "kernel_library_packed.hpp"
#include "tie/kernels/batched_sampler.hpp"

namespace tie {

struct TimeInformedSampling::Kernels {
  kernels::BatchedSampler sampler;

  // Per-batch outputs of the sampler, grown once to the batch size.
  std::vector<double> t;
  std::vector<std::uint8_t> fallback;
  std::vector<std::int32_t> attempts;

  // Batches smaller than kAhead (B = 1 is classic SST) are served from samples drawn kAhead at a
  // time: sample i is a function of (T, seed, i) only, so drawing ahead changes no sample, and
  // the cache is dropped when T or the seed changes. The kernels' fixed cost per call is paid
  // once per kAhead samples instead of once per iteration.
  static constexpr std::size_t kAhead = 64;
  Eigen::MatrixXd ahead;
  std::vector<double> ahead_t;
  std::vector<std::uint8_t> ahead_fallback;
  std::vector<std::int32_t> ahead_attempts;
  double ahead_T = kNoSolution;
  std::uint64_t ahead_seed = 0, ahead_first = 0;

  // Every sampler and proposal: the kernels reproduce the engine's scalar references
  // (TimeInformedSampler, UniformTimeInformedSampler) bit for bit, on any thread count.
  Kernels(const kernels::PackedLibrary& packed, const Box& bounds, const SamplerOptions& options)
      : sampler(packed, bounds, options) {}

  // Whether samples [first, first + count) of (T, seed) are in the draw-ahead cache. ahead_T
  // starts at kNoSolution, which is never asked for: no hit before the first draw.
  bool cached(double T, std::uint64_t seed, std::uint64_t first, std::size_t count) const {
    return T == ahead_T && seed == ahead_seed && first >= ahead_first &&
           first - ahead_first + count <= kAhead;
  }

  void drawAhead(double T, std::uint64_t seed, std::uint64_t first, Eigen::Index n) {
    if (ahead.cols() == 0) {
      ahead.resize(n, Eigen::Index(kAhead));
      ahead_t.resize(kAhead);
      ahead_fallback.resize(kAhead);
      ahead_attempts.resize(kAhead);
    }
    const kernels::SampleOutputView out{std::span(ahead.data(), std::size_t(ahead.size())),
                                        int(ahead.rows()), ahead_t, ahead_fallback, ahead_attempts};
    sampler.sampleParallel(T, seed, first, out);
    ahead_T = T;
    ahead_seed = seed;
    ahead_first = first;
  }
};

TimeInformedSampling::TimeInformedSampling(const Problem& problem,
                                           std::shared_ptr<const KernelLibrary> library,
                                           const SamplerOptions& options)
    : uniform_(problem.state_bounds),
      library_(std::move(library)),
      kernels_(
          std::make_unique<Kernels>(library_->packed().library, problem.state_bounds, options)) {}

TimeInformedSampling::~TimeInformedSampling() = default;

void TimeInformedSampling::sampleBatch(double best_cost, std::uint64_t seed,
                                       std::uint64_t first_index, StateBatch samples) {
  if (best_cost == kNoSolution) {
    uniform_.sampleBatch(best_cost, seed, first_index, samples);
    return;
  }
  Kernels& k = *kernels_;
  const auto count = static_cast<std::size_t>(samples.cols());
  if (count < Kernels::kAhead) {
    if (!k.cached(best_cost, seed, first_index, count))
      k.drawAhead(best_cost, seed, first_index, samples.rows());
    // Counted as delivered, so that the counters do not depend on the draw-ahead.
    const auto offset = static_cast<Eigen::Index>(first_index - k.ahead_first);
    samples = k.ahead.middleCols(offset, Eigen::Index(count));
    for (std::size_t j = 0; j < count; ++j) fallbacks_ += k.ahead_fallback[std::size_t(offset) + j];
    calls_ += count;
    return;
  }
  if (k.t.size() < count) {
    k.t.resize(count);
    k.fallback.resize(count);
    k.attempts.resize(count);
  }
  // Column j of the contiguous sample matrix is sample first_index + j.
  const kernels::SampleOutputView out{std::span(samples.data(), std::size_t(samples.size())),
                                      int(samples.rows()), std::span(k.t).first(count),
                                      std::span(k.fallback).first(count),
                                      std::span(k.attempts).first(count)};
  fallbacks_ += k.sampler.sampleParallel(best_cost, seed, first_index, out);
  calls_ += count;
}

void TimeInformedSampling::addCounters(StrategyCounters& counters) const {
  counters.emplace_back("sampler_calls", calls_);
  counters.emplace_back("fallbacks", fallbacks_);
}

}  // namespace tie
