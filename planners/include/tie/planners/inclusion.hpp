#pragma once
// Part of a composed strategy (composed_strategy.hpp): which candidate vertices may join the tree,
// and whether the tree is re-decided after an improvement. The shipped parts are KeepAll (below)
// and TimeInformedInclusion (Alg. 2).
#include <cstdint>
#include <span>

#include "tie/planners/exploration_strategy.hpp"

namespace tie {

class Inclusion {
 public:
  virtual ~Inclusion() = default;
  // As ExplorationStrategy::includeBatch.
  virtual void includeBatch(double best_cost, ConstStateBatch states, std::span<const double> costs,
                            std::span<std::uint8_t> keep) = 0;
  virtual bool recheckTreeOnImprovement() const { return false; }
  virtual void addCounters(StrategyCounters& counters) const { (void)counters; }
  // ExplorationStrategy::timeToGoalBound: what the test knows of the time from x to the goal.
  virtual double timeToGoalBound(const Eigen::Ref<const Eigen::VectorXd>& x) const {
    (void)x;
    return 0.0;
  }
};

// Every candidate joins the tree (SST's own rule decides).
class KeepAll final : public Inclusion {
 public:
  void includeBatch(double, ConstStateBatch, std::span<const double>,
                    std::span<std::uint8_t> keep) override {
    std::fill(keep.begin(), keep.end(), std::uint8_t{1});
  }
};

}  // namespace tie
