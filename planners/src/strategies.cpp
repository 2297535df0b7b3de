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
                                                 const ReachLibrary& library)
    : InformedPropagation(problem),
      sampler_(library, problem.state_bounds, problem.tie.n_s),
      inclusion_(library) {}

void TimeInformedExploration::sampleBatch(double best_cost, std::uint64_t seed,
                                          std::uint64_t first_index,
                                          Eigen::Ref<Eigen::MatrixXd> samples) {
  if (best_cost == kNoSolution) {
    UniformExploration::sampleBatch(best_cost, seed, first_index, samples);
    return;
  }
  for (Eigen::Index i = 0; i < samples.cols(); ++i) {
    samples.col(i) = sampler_.sample(best_cost, seed, first_index + std::uint64_t(i)).x;
  }
}

void TimeInformedExploration::includeBatch(double best_cost,
                                           const Eigen::Ref<const Eigen::MatrixXd>& states,
                                           std::span<const double> costs,
                                           std::span<std::uint8_t> keep) {
  for (std::size_t i = 0; i < keep.size(); ++i) {
    keep[i] = best_cost == kNoSolution ||
              inclusion_.include(states.col(Eigen::Index(i)), costs[i], best_cost);
  }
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
