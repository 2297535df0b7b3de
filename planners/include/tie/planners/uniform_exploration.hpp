#pragma once
// Uni: uniform samples over the state bounds, unbounded propagation, every candidate kept.
#include "tie/planners/exploration_strategy.hpp"

namespace tie {

class UniformExploration : public ExplorationStrategy {
 public:
  explicit UniformExploration(const Problem& problem) : bounds_(problem.state_bounds) {}
  std::string name() const override { return "uniform"; }
  void sampleBatch(double best_cost, std::uint64_t seed, std::uint64_t first_index,
                   StateBatch samples) override;

 protected:
  Box bounds_;
};

}  // namespace tie
