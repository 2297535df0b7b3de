// Alg. 2 through the batched kernels (see the header).
#include "tie/planners/time_informed_inclusion.hpp"

#include "kernel_library_packed.hpp"
#include "tie/kernels/batched_inclusion.hpp"

namespace tie {

struct TimeInformedInclusion::Kernels {
  kernels::BatchedInclusion inclusion;
};

TimeInformedInclusion::TimeInformedInclusion(std::shared_ptr<const KernelLibrary> library,
                                             TauGrid grid, bool recheck_tree)
    : library_(std::move(library)),
      kernels_(std::make_unique<const Kernels>(
          Kernels{kernels::BatchedInclusion(library_->packed().library)})),
      recheck_tree_(recheck_tree) {
  if (grid == TauGrid::paper) paper_grid_.emplace(library_->library(), TauGrid::paper);
}

TimeInformedInclusion::~TimeInformedInclusion() = default;

void TimeInformedInclusion::includeBatch(double best_cost, ConstStateBatch states,
                                         std::span<const double> costs,
                                         std::span<std::uint8_t> keep) {
  if (best_cost == kNoSolution) {
    std::fill(keep.begin(), keep.end(), std::uint8_t{1});
    return;
  }
  if (paper_grid_) {
    for (std::size_t i = 0; i < costs.size(); ++i) {
      keep[i] = paper_grid_->include(states.col(Eigen::Index(i)), costs[i], best_cost);
    }
    return;
  }
  kernels_->inclusion.includeParallel(
      {std::span(states.data(), std::size_t(states.size())), int(states.rows()), costs.size()},
      costs, best_cost, keep);
}

double TimeInformedInclusion::timeToGoalBound(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  const double bound = library_->library().lowerBound(x);
  return bound < 0.0 ? kNoSolution : bound;
}

}  // namespace tie
