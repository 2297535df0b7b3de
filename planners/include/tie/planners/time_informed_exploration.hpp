#pragma once
// TIE: once a solution of cost T exists, samples come from Algorithm 1 (the time-informed
// sampler), every candidate vertex is decided by Algorithm 2 (sound tau grid), and propagation is
// bounded as in IP. Before the first solution it is uniform exploration.
// Both algorithms run through the batched kernels (kernels/), which give exactly the answers of
// the engine's scalar TimeInformedSampler and VertexInclusion, in parallel over the batch (in the
// caller's oneTBB arena). The kernels live behind a pointer, so that this header (and everything
// that includes it) needs neither the kernels' nor oneTBB's headers.
// TauGrid::paper swaps Alg. 2 for the paper's literal tau grid (scalar reference, for the study
// that measures what the sound grid changes); it may reject improving vertices.
#include <memory>

#include "tie/engine/reach_library.hpp"
#include "tie/engine/sampler_options.hpp"
#include "tie/engine/vertex_inclusion.hpp"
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
    // Which time-informed sampler draws the samples (sampler_options.hpp): the paper's Alg. 1
    // or the exactly uniform one, from member or fused proposals (automatic: the sampler's
    // default, resolveProposal).
    SamplerKind sampler = SamplerKind::paper;
    ProposalKind proposal = ProposalKind::automatic;
  };
  // `library` must outlive the strategy.
  TimeInformedExploration(const Problem& problem, const ReachLibrary& library)
      : TimeInformedExploration(problem, library, Options{}) {}
  TimeInformedExploration(const Problem& problem, const ReachLibrary& library, Options options);
  ~TimeInformedExploration() override;

  std::string name() const override { return "tie"; }
  void sampleBatch(double best_cost, std::uint64_t seed, std::uint64_t first_index,
                   StateBatch samples) override;
  void includeBatch(double best_cost, ConstStateBatch states, std::span<const double> costs,
                    std::span<std::uint8_t> keep) override;
  // A vertex outside the shrunken time-informed set cannot be on an improving trajectory.
  bool recheckTreeOnImprovement() const override { return options_.recheck_tree; }
  std::uint64_t samplerCalls() const override { return calls_; }
  std::uint64_t fallbacks() const override { return fallbacks_; }
  const Options& options() const { return options_; }

 private:
  struct Kernels;  // the packed library, the batched sampler and inclusion, the draw-ahead cache
  std::unique_ptr<Kernels> kernels_;
  Options options_;
  std::uint64_t calls_ = 0, fallbacks_ = 0;
};

}  // namespace tie
