#pragma once
// TIE: once a solution of cost T exists, samples come from Algorithm 1 (the time-informed
// sampler), every candidate vertex is decided by Algorithm 2 (sound tau grid), and propagation is
// bounded as in IP. Before the first solution it is uniform exploration.
// Both algorithms run through the batched kernels (kernels/), which give exactly the answers of
// the engine's scalar TimeInformedSampler and VertexInclusion, in parallel over the batch (in the
// caller's oneTBB arena).
// TauGrid::paper swaps Alg. 2 for the paper's literal tau grid (scalar reference, for the study
// that measures what the sound grid changes); it may reject improving vertices.
#include <optional>
#include <vector>

#include "tie/engine/vertex_inclusion.hpp"

#include "tie/kernels/batched_inclusion.hpp"
#include "tie/kernels/batched_sampler.hpp"
#include "tie/kernels/packed_library.hpp"
#include "tie/planners/informed_propagation.hpp"

namespace tie {

class TimeInformedExploration : public InformedPropagation {
 public:
  TimeInformedExploration(const Problem& problem, const ReachLibrary& library,
                          TauGrid grid = TauGrid::sound);
  std::string name() const override { return "tie"; }
  void sampleBatch(double best_cost, std::uint64_t seed, std::uint64_t first_index,
                   Eigen::Ref<Eigen::MatrixXd> samples) override;
  void includeBatch(double best_cost, const Eigen::Ref<const Eigen::MatrixXd>& states,
                    std::span<const double> costs, std::span<std::uint8_t> keep) override;
  std::uint64_t samplerCalls() const override { return calls_; }
  std::uint64_t fallbacks() const override { return fallbacks_; }

 private:
  kernels::PackedLibrary packed_;
  kernels::BatchedSampler sampler_;
  kernels::BatchedInclusion inclusion_;
  std::optional<VertexInclusion> paper_grid_;  // set for TauGrid::paper only
  std::uint64_t calls_ = 0, fallbacks_ = 0;
  // Per-batch outputs of the sampler, grown once to the batch size.
  std::vector<double> t_;
  std::vector<std::uint8_t> fallback_;
  std::vector<std::int32_t> attempts_;
};

}  // namespace tie
