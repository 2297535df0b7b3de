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
  struct Options {
    TauGrid grid = TauGrid::sound;
    // Re-decide the tree's active vertices with Alg. 2 after every improvement (see
    // ExplorationStrategy::recheckTreeOnImprovement); off = the paper's TIE, which tests only
    // new candidates.
    bool recheck_tree = true;
  };
  TimeInformedExploration(const Problem& problem, const ReachLibrary& library)
      : TimeInformedExploration(problem, library, Options{}) {}
  TimeInformedExploration(const Problem& problem, const ReachLibrary& library, Options options);
  std::string name() const override { return "tie"; }
  void sampleBatch(double best_cost, std::uint64_t seed, std::uint64_t first_index,
                   Eigen::Ref<Eigen::MatrixXd> samples) override;
  void includeBatch(double best_cost, const Eigen::Ref<const Eigen::MatrixXd>& states,
                    std::span<const double> costs, std::span<std::uint8_t> keep) override;
  // A vertex outside the shrunken time-informed set cannot be on an improving trajectory.
  bool recheckTreeOnImprovement() const override { return recheck_tree_; }
  std::uint64_t samplerCalls() const override { return calls_; }
  std::uint64_t fallbacks() const override { return fallbacks_; }

 private:
  kernels::PackedLibrary packed_;
  kernels::BatchedSampler sampler_;
  kernels::BatchedInclusion inclusion_;
  std::optional<VertexInclusion> paper_grid_;  // set for TauGrid::paper only
  bool recheck_tree_;
  std::uint64_t calls_ = 0, fallbacks_ = 0;
  // Per-batch outputs of the sampler, grown once to the batch size.
  std::vector<double> t_;
  std::vector<std::uint8_t> fallback_;
  std::vector<std::int32_t> attempts_;
  // Batches smaller than kAhead (B = 1 is classic SST) are served from samples drawn kAhead at a
  // time: sample i is a function of (T, seed, i) only, so drawing ahead changes no sample, and
  // the cache is dropped when T or the seed changes. The kernels' fixed cost per call is paid
  // once per kAhead samples instead of once per iteration.
  static constexpr std::size_t kAhead = 64;
  Eigen::MatrixXd ahead_;
  std::vector<double> ahead_t_;
  std::vector<std::uint8_t> ahead_fallback_;
  std::vector<std::int32_t> ahead_attempts_;
  double ahead_T_ = kNoSolution;
  std::uint64_t ahead_seed_ = 0, ahead_first_ = 0;
};

}  // namespace tie
