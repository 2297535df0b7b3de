#pragma once
// A strategy assembled from its parts: a sampling (where samples come from), an inclusion test
// (which candidates join the tree) and a propagation bound. uniform, ip and tie are such
// compositions (the strategy registry names their parts); a new strategy is a new composition,
// possibly of parts of its own (examples/custom_strategy).
#include <memory>

#include "tie/planners/exploration_strategy.hpp"
#include "tie/planners/inclusion.hpp"
#include "tie/planners/propagation_bound.hpp"
#include "tie/planners/sampling.hpp"

namespace tie {

class ComposedStrategy final : public ExplorationStrategy {
 public:
  ComposedStrategy(std::unique_ptr<Sampling> sampling, std::unique_ptr<Inclusion> inclusion,
                   std::unique_ptr<PropagationBound> bound, PlannerFeatures features = {})
      : sampling_(std::move(sampling)),
        inclusion_(std::move(inclusion)),
        bound_(std::move(bound)),
        features_(features) {}

  void sampleBatch(double best_cost, std::uint64_t seed, std::uint64_t first_index,
                   StateBatch samples) override {
    sampling_->sampleBatch(best_cost, seed, first_index, samples);
  }
  double propagationLimit(double t, double best_cost) const override {
    return bound_->limit(t, best_cost);
  }
  void includeBatch(double best_cost, ConstStateBatch states, std::span<const double> costs,
                    std::span<std::uint8_t> keep) override {
    inclusion_->includeBatch(best_cost, states, costs, keep);
  }
  bool recheckTreeOnImprovement() const override { return inclusion_->recheckTreeOnImprovement(); }
  StrategyCounters counters() const override {
    StrategyCounters c;
    sampling_->addCounters(c);
    inclusion_->addCounters(c);
    return c;
  }

  PlannerFeatures plannerFeatures() const override { return features_; }
  double timeToGoalBound(const Eigen::Ref<const Eigen::VectorXd>& x) const override {
    return inclusion_->timeToGoalBound(x);
  }

  Sampling& sampling() { return *sampling_; }
  Inclusion& inclusion() { return *inclusion_; }
  const PropagationBound& bound() const { return *bound_; }

 private:
  std::unique_ptr<Sampling> sampling_;
  std::unique_ptr<Inclusion> inclusion_;
  std::unique_ptr<PropagationBound> bound_;
  PlannerFeatures features_;
};

}  // namespace tie
