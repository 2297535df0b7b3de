// TIE through the batched kernels (see the header). The kernels and their buffers are private to
// this file.
#include "tie/planners/time_informed_exploration.hpp"

#include <optional>
#include <vector>

#include "tie/kernels/batched_inclusion.hpp"
#include "tie/kernels/batched_sampler.hpp"
#include "tie/kernels/packed_library.hpp"

namespace tie {

struct TimeInformedExploration::Kernels {
  kernels::PackedLibrary packed;
  kernels::BatchedSampler sampler;
  kernels::BatchedInclusion inclusion;
  std::optional<VertexInclusion> paper_grid;  // set for TauGrid::paper only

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

  Kernels(const Problem& problem, const ReachLibrary& library, const Options& options)
      : packed(library),
        // Every sampler and proposal: the kernels reproduce the engine's scalar references
        // (TimeInformedSampler, UniformTimeInformedSampler) bit for bit, on any thread count.
        sampler(
            packed, problem.state_bounds,
            SamplerOptions{
                .sampler = options.sampler, .proposal = options.proposal, .n_s = problem.tie.n_s}),
        inclusion(packed) {
    if (options.grid == TauGrid::paper) paper_grid.emplace(library, TauGrid::paper);
  }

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

TimeInformedExploration::TimeInformedExploration(const Problem& problem,
                                                 const ReachLibrary& library, Options options)
    : InformedPropagation(problem),
      kernels_(std::make_unique<Kernels>(problem, library, options)),
      options_(options) {}

TimeInformedExploration::~TimeInformedExploration() = default;

void TimeInformedExploration::sampleBatch(double best_cost, std::uint64_t seed,
                                          std::uint64_t first_index, StateBatch samples) {
  if (best_cost == kNoSolution) {
    UniformExploration::sampleBatch(best_cost, seed, first_index, samples);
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

void TimeInformedExploration::includeBatch(double best_cost, ConstStateBatch states,
                                           std::span<const double> costs,
                                           std::span<std::uint8_t> keep) {
  if (best_cost == kNoSolution) {
    std::fill(keep.begin(), keep.end(), std::uint8_t{1});
    return;
  }
  const Kernels& k = *kernels_;
  if (k.paper_grid) {
    for (std::size_t i = 0; i < costs.size(); ++i) {
      keep[i] = k.paper_grid->include(states.col(Eigen::Index(i)), costs[i], best_cost);
    }
    return;
  }
  k.inclusion.includeParallel(
      {std::span(states.data(), std::size_t(states.size())), int(states.rows()), costs.size()},
      costs, best_cost, keep);
}

}  // namespace tie
