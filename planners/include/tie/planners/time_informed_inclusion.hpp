#pragma once
// Alg. 2 as an inclusion part: once a solution of cost T exists, a candidate with cost-to-come t
// is kept iff it lies in a backward set of the sound tau grid (vertex_inclusion.hpp), decided by
// the batched kernels (exactly VertexInclusion's answers, in parallel over the batch).
// TauGrid::paper swaps in the paper's literal grid (the scalar reference, for the study that
// measures what the sound grid changes; it may reject improving vertices). With `recheck_tree`,
// the tree's active vertices are re-decided after every improvement (off: the paper's TIE, which
// tests only new candidates).
#include <memory>
#include <optional>

#include "tie/engine/vertex_inclusion.hpp"
#include "tie/planners/inclusion.hpp"
#include "tie/planners/kernel_library.hpp"

namespace tie {

class TimeInformedInclusion final : public Inclusion {
 public:
  TimeInformedInclusion(std::shared_ptr<const KernelLibrary> library, TauGrid grid,
                        bool recheck_tree);
  ~TimeInformedInclusion() override;

  void includeBatch(double best_cost, ConstStateBatch states, std::span<const double> costs,
                    std::span<std::uint8_t> keep) override;
  // A vertex outside the shrunken time-informed set cannot be on an improving trajectory.
  bool recheckTreeOnImprovement() const override { return recheck_tree_; }
  // The library's bound: delta x the first k with x in B_k (ReachLibrary::lowerBound), +infinity
  // when no backward set of the library holds x.
  double timeToGoalBound(const Eigen::Ref<const Eigen::VectorXd>& x) const override;

 private:
  struct Kernels;  // the batched inclusion kernel
  std::shared_ptr<const KernelLibrary> library_;
  std::unique_ptr<const Kernels> kernels_;
  std::optional<VertexInclusion> paper_grid_;  // set for TauGrid::paper only
  bool recheck_tree_;
};

}  // namespace tie
