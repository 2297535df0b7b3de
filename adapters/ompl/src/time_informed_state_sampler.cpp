#include "tie/ompl/time_informed_state_sampler.hpp"

#include <ompl/base/StateSpace.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <cmath>

#include "tie/engine/input_error.hpp"
#include "tie/engine/uniform_time_informed_sampler.hpp"

namespace ob = ompl::base;

namespace tie::ompl_adapter {

TimeInformedStateSampler::TimeInformedStateSampler(const ob::StateSpace* space,
                                                   std::shared_ptr<const ReachLibrary> library,
                                                   Box state_bounds, int n_s, CostGetter best_cost,
                                                   std::uint64_t seed,
                                                   std::shared_ptr<SamplerCounters> counters)
    : TimeInformedStateSampler(space, std::move(library), std::move(state_bounds),
                               SamplerOptions{.n_s = n_s}, std::move(best_cost), seed,
                               std::move(counters)) {}

TimeInformedStateSampler::TimeInformedStateSampler(const ob::StateSpace* space,
                                                   std::shared_ptr<const ReachLibrary> library,
                                                   Box state_bounds, const SamplerOptions& options,
                                                   CostGetter best_cost, std::uint64_t seed,
                                                   std::shared_ptr<SamplerCounters> counters)
    : ob::StateSampler(space),
      library_(std::move(library)),
      bounds_(std::move(state_bounds)),
      sampler_(makeInformedSampler(*library_, bounds_, options)),
      best_cost_(std::move(best_cost)),
      seed_(seed),
      counters_(std::move(counters)),
      fallback_(space->allocDefaultStateSampler()) {
  if (space->getType() != ob::STATE_SPACE_REAL_VECTOR)
    throw InputError("TimeInformedStateSampler: the state space must be a RealVectorStateSpace");
  if (int(space->getDimension()) < bounds_.lower.size())
    throw InputError(
        "TimeInformedStateSampler: the state space has fewer dimensions than the model");
}

void TimeInformedStateSampler::write(const Eigen::VectorXd& x, ob::State* state) const {
  double* y = state->as<ob::RealVectorStateSpace::StateType>()->values;
  const auto dim = Eigen::Index(space_->getDimension());
  for (Eigen::Index i = 0; i < dim; ++i) y[i] = i < x.size() ? x[i] : 0.0;
}

void TimeInformedStateSampler::sampleUniform(ob::State* state) {
  const double T = best_cost_();
  const std::uint64_t index = index_++;
  if (!std::isfinite(T)) {
    RandomStream rng(seed_, index);
    Eigen::VectorXd x(bounds_.lower.size());
    for (Eigen::Index i = 0; i < x.size(); ++i)
      x[i] = rng.uniform(bounds_.lower[i], bounds_.upper[i]);
    write(x, state);
    if (counters_) ++counters_->uniform;
    return;
  }
  const InformedSample s = sampler_->sample(T, seed_, index);
  write(s.x, state);
  if (counters_) {
    ++counters_->calls;
    if (s.fallback) ++counters_->fallbacks;
  }
}

void TimeInformedStateSampler::sampleUniformNear(ob::State* state, const ob::State* near,
                                                 double distance) {
  fallback_->sampleUniformNear(state, near, distance);
}

void TimeInformedStateSampler::sampleGaussian(ob::State* state, const ob::State* mean,
                                              double stdDev) {
  fallback_->sampleGaussian(state, mean, stdDev);
}

ob::StateSamplerAllocator timeInformedSamplerAllocator(
    std::shared_ptr<const ReachLibrary> library, Box state_bounds, const SamplerOptions& options,
    TimeInformedStateSampler::CostGetter best_cost, std::uint64_t seed,
    std::shared_ptr<SamplerCounters> counters) {
  auto made = std::make_shared<std::atomic<std::uint64_t>>(0);
  return [=](const ob::StateSpace* space) -> ob::StateSamplerPtr {
    return std::make_shared<TimeInformedStateSampler>(space, library, state_bounds, options,
                                                      best_cost, seed + (*made)++, counters);
  };
}

ob::StateSamplerAllocator timeInformedSamplerAllocator(
    std::shared_ptr<const ReachLibrary> library, Box state_bounds, int n_s,
    TimeInformedStateSampler::CostGetter best_cost, std::uint64_t seed,
    std::shared_ptr<SamplerCounters> counters) {
  return timeInformedSamplerAllocator(std::move(library), std::move(state_bounds),
                                      SamplerOptions{.n_s = n_s}, std::move(best_cost), seed,
                                      std::move(counters));
}

}  // namespace tie::ompl_adapter
