// The shipped exploration strategies and their factory.
#include "tie/engine/ball_sampler.hpp"
#include "tie/engine/input_error.hpp"
#include "tie/planners/informed_propagation.hpp"
#include "tie/planners/time_informed_exploration.hpp"
#include "tie/planners/uniform_exploration.hpp"

namespace tie {

void UniformExploration::sampleBatch(double, std::uint64_t seed, std::uint64_t first_index,
                                     Eigen::Ref<Eigen::MatrixXd> samples) {
  for (Eigen::Index i = 0; i < samples.cols(); ++i) {
    RandomStream rng(seed, first_index + static_cast<std::uint64_t>(i));
    for (Eigen::Index j = 0; j < samples.rows(); ++j) {
      samples(j, i) = rng.uniform(bounds_.lower[j], bounds_.upper[j]);
    }
  }
}

TimeInformedExploration::TimeInformedExploration(const Problem& problem,
                                                 const ReachLibrary& library, Options options)
    : InformedPropagation(problem),
      packed_(library),
      sampler_(packed_, problem.state_bounds, problem.tie.n_s),
      inclusion_(packed_),
      recheck_tree_(options.recheck_tree) {
  if (options.grid == TauGrid::paper) paper_grid_.emplace(library, TauGrid::paper);
}

void TimeInformedExploration::sampleBatch(double best_cost, std::uint64_t seed,
                                          std::uint64_t first_index,
                                          Eigen::Ref<Eigen::MatrixXd> samples) {
  if (best_cost == kNoSolution) {
    UniformExploration::sampleBatch(best_cost, seed, first_index, samples);
    return;
  }
  const auto count = static_cast<std::size_t>(samples.cols());
  if (count < kAhead) {
    // ahead_T_ starts at kNoSolution, which never reaches this branch: no hit before the first
    // draw.
    const bool hit = best_cost == ahead_T_ && seed == ahead_seed_ && first_index >= ahead_first_ &&
                     first_index - ahead_first_ + count <= kAhead;
    if (!hit) {
      if (ahead_.cols() == 0) {
        ahead_.resize(samples.rows(), Eigen::Index(kAhead));
        ahead_t_.resize(kAhead);
        ahead_fallback_.resize(kAhead);
        ahead_attempts_.resize(kAhead);
      }
      const kernels::SampleOutputView out{std::span(ahead_.data(), std::size_t(ahead_.size())),
                                          int(ahead_.rows()), ahead_t_, ahead_fallback_,
                                          ahead_attempts_};
      sampler_.sampleParallel(best_cost, seed, first_index, out);
      ahead_T_ = best_cost;
      ahead_seed_ = seed;
      ahead_first_ = first_index;
    }
    // Counted as delivered, so that the counters do not depend on the draw-ahead.
    const auto offset = static_cast<Eigen::Index>(first_index - ahead_first_);
    samples = ahead_.middleCols(offset, Eigen::Index(count));
    for (std::size_t j = 0; j < count; ++j) fallbacks_ += ahead_fallback_[std::size_t(offset) + j];
    calls_ += count;
    return;
  }
  if (t_.size() < count) {
    t_.resize(count);
    fallback_.resize(count);
    attempts_.resize(count);
  }
  // Column j of the (column-major, contiguous) sample matrix is sample first_index + j.
  const kernels::SampleOutputView out{std::span(samples.data(), std::size_t(samples.size())),
                                      int(samples.rows()), std::span(t_).first(count),
                                      std::span(fallback_).first(count),
                                      std::span(attempts_).first(count)};
  fallbacks_ += sampler_.sampleParallel(best_cost, seed, first_index, out);
  calls_ += count;
}

void TimeInformedExploration::includeBatch(double best_cost,
                                           const Eigen::Ref<const Eigen::MatrixXd>& states,
                                           std::span<const double> costs,
                                           std::span<std::uint8_t> keep) {
  if (best_cost == kNoSolution) {
    std::fill(keep.begin(), keep.end(), std::uint8_t{1});
    return;
  }
  if (paper_grid_) {
    for (std::size_t i = 0; i < costs.size(); ++i) {
      keep[i] = paper_grid_->include(states.col(Eigen::Index(i)), costs[i], best_cost);
    }
    return;
  }
  inclusion_.includeParallel(
      {std::span(states.data(), std::size_t(states.size())), int(states.rows()), costs.size()},
      costs, best_cost, keep);
}

std::unique_ptr<ExplorationStrategy> makeStrategy(const std::string& name, const Problem& problem,
                                                  const ReachLibrary* library) {
  if (name == "uniform") return std::make_unique<UniformExploration>(problem);
  if (name == "ip") return std::make_unique<InformedPropagation>(problem);
  if (name == "tie") {
    if (!library) throw InputError("strategy 'tie' needs a reachability library");
    return std::make_unique<TimeInformedExploration>(problem, *library);
  }
  throw InputError("--strategy: unknown strategy '" + name + "' (expected uniform, ip or tie)");
}

}  // namespace tie
