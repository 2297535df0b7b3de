#pragma once
// TIE: once a solution of cost T exists, samples come from Algorithm 1 (the time-informed
// sampler), every candidate vertex is decided by Algorithm 2 (sound tau grid), and propagation is
// bounded as in IP. Before the first solution it is uniform exploration.
#include "tie/engine/time_informed_sampler.hpp"
#include "tie/engine/vertex_inclusion.hpp"
#include "tie/planners/informed_propagation.hpp"

namespace tie {

class TimeInformedExploration : public InformedPropagation {
 public:
  TimeInformedExploration(const Problem& problem, const ReachLibrary& library);
  std::string name() const override { return "tie"; }
  void sampleBatch(double best_cost, std::uint64_t seed, std::uint64_t first_index,
                   Eigen::Ref<Eigen::MatrixXd> samples) override;
  void includeBatch(double best_cost, const Eigen::Ref<const Eigen::MatrixXd>& states,
                    std::span<const double> costs, std::span<std::uint8_t> keep) override;
  std::uint64_t samplerCalls() const override { return sampler_.calls(); }
  std::uint64_t fallbacks() const override { return sampler_.fallbacks(); }

 private:
  TimeInformedSampler sampler_;
  VertexInclusion inclusion_;
};

}  // namespace tie
