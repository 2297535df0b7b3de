#pragma once
// How SST explores: where the samples come from, how far a vertex may be propagated, and which
// candidate vertices may join the tree. One strategy object per run; users add their own by
// deriving from ExplorationStrategy. Every call takes a whole batch.
//
// best_cost is +infinity until the first solution; before it every shipped strategy behaves like
// uniform exploration.
#include <Eigen/Dense>
#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <string>

#include "tie/engine/problem.hpp"
#include "tie/engine/reach_library.hpp"

namespace tie {

inline constexpr double kNoSolution = std::numeric_limits<double>::infinity();

class ExplorationStrategy {
 public:
  virtual ~ExplorationStrategy() = default;
  virtual std::string name() const = 0;

  // Fills the columns of `samples` (n x B). Column i must depend only on (seed, first_index + i)
  // and best_cost, so that a run does not depend on the thread count.
  virtual void sampleBatch(double best_cost, std::uint64_t seed, std::uint64_t first_index,
                           Eigen::Ref<Eigen::MatrixXd> samples) = 0;

  // Longest duration a vertex with cost-to-come t may be propagated for; <= 0: do not expand it.
  virtual double propagationLimit(double /*t*/, double /*best_cost*/) const {
    return std::numeric_limits<double>::infinity();
  }

  // keep[i] = whether candidate vertex i (column i of states, cost-to-come costs[i]) may join the
  // tree.
  virtual void includeBatch(double best_cost, const Eigen::Ref<const Eigen::MatrixXd>& states,
                            std::span<const double> costs, std::span<std::uint8_t> keep) {
    (void)best_cost, (void)states, (void)costs;
    std::fill(keep.begin(), keep.end(), std::uint8_t{1});
  }

  // Whether the planner re-decides the active tree vertices with includeBatch after every
  // improvement of the best cost. A rejected vertex is deactivated (SST's inactive state: never
  // selected again, kept while it has children or represents a witness), so that selection
  // spends its iterations on vertices that can still improve the solution.
  virtual bool recheckTreeOnImprovement() const { return false; }

  virtual std::uint64_t samplerCalls() const { return 0; }
  virtual std::uint64_t fallbacks() const { return 0; }
};

// Names accepted by makeStrategy (and `tie plan --strategy`).
inline constexpr const char* kStrategyNames[] = {"uniform", "ip", "tie"};

// "uniform", "ip" or "tie"; throws InputError otherwise. `library` is needed by "tie" only (it
// must outlive the strategy); it may be null for the others.
std::unique_ptr<ExplorationStrategy> makeStrategy(const std::string& name, const Problem& problem,
                                                  const ReachLibrary* library);

}  // namespace tie
