#pragma once
// Part of a composed strategy (composed_strategy.hpp): where its samples come from. The shipped
// parts are UniformSampling (below) and TimeInformedSampling (Alg. 1).
#include <cstdint>

#include "tie/engine/problem.hpp"
#include "tie/planners/exploration_strategy.hpp"

namespace tie {

class Sampling {
 public:
  virtual ~Sampling() = default;
  // As ExplorationStrategy::sampleBatch: column i a function of (seed, first_index + i) and
  // best_cost only.
  virtual void sampleBatch(double best_cost, std::uint64_t seed, std::uint64_t first_index,
                           StateBatch samples) = 0;
  virtual void addCounters(StrategyCounters& counters) const { (void)counters; }
};

// Uniform samples of the state bounds: sample i from the random stream (seed, i).
class UniformSampling final : public Sampling {
 public:
  explicit UniformSampling(Box bounds) : bounds_(std::move(bounds)) {}
  void sampleBatch(double best_cost, std::uint64_t seed, std::uint64_t first_index,
                   StateBatch samples) override;

 private:
  Box bounds_;
};

}  // namespace tie
