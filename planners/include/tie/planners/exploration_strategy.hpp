#pragma once
// How SST explores: where the samples come from, how far a vertex may be propagated, and which
// candidate vertices may join the tree. One strategy object per run; every call takes a whole
// batch. The shipped strategies are compositions of three parts (composed_strategy.hpp:
// sampling, inclusion, propagation bound), named by the strategy registry; a user may compose
// parts of their own or derive from ExplorationStrategy directly.
//
// best_cost is +infinity until the first solution; before it every shipped strategy behaves like
// uniform exploration.
#include <Eigen/Dense>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace tie {

inline constexpr double kNoSolution = std::numeric_limits<double>::infinity();

// A batch of B states as an n x B matrix whose columns are contiguous (the storage of an
// Eigen::MatrixXd, or of its leftCols()): strategies hand .data() to the batched kernels, which
// read and write state j at data() + j n. A Map cannot be made from a strided block by accident
// (an Eigen::Ref could, and a kernel would then read or write the wrong entries).
using StateBatch = Eigen::Map<Eigen::MatrixXd>;
using ConstStateBatch = Eigen::Map<const Eigen::MatrixXd>;

// A strategy's own counters by name ("sampler_calls", "fallbacks"), in the order it reports
// them: the planner's stats and every front end's documents carry them as they are, so a new
// strategy's counters need no change anywhere else.
using StrategyCounters = std::vector<std::pair<std::string, std::uint64_t>>;

// What the planner does beyond SST's extensions for a strategy (docs/planner.md, "Steering"):
// exact ZOH steering (tie/engine/zoh_steering.hpp) into the goal set from promising new vertices
// and along the best path, and several controls per extension.
struct PlannerFeatures {
  // Steer new vertices whose time-to-goal bound leaves room (ExplorationStrategy::timeToGoalBound)
  // into the goal set; a valid steered segment is a solution.
  bool goal_connection = false;
  // After every improvement, shortcut the best path with steered segments (fewer steps, valid at
  // every step); the refined path joins the tree and its cost becomes the best cost at once.
  bool refinement = false;
  // Controls drawn per extension (each with its own duration); the valid end nearest the sample
  // is kept. 1: SST as published.
  int directed_controls = 1;
  // The steering's LP budget: 64 LP solves plus one per this many iterations (a deterministic
  // unit, so plans do not depend on the machine's speed; docs/planner.md, "Steering", measures
  // the share of a run it takes).
  int iterations_per_lp = 32;
};

class ExplorationStrategy {
 public:
  virtual ~ExplorationStrategy() = default;

  // Fills the columns of `samples` (n x B). Column i must depend only on (seed, first_index + i)
  // and best_cost, so that a run does not depend on the thread count.
  virtual void sampleBatch(double best_cost, std::uint64_t seed, std::uint64_t first_index,
                           StateBatch samples) = 0;

  // Longest duration a vertex with cost-to-come t may be propagated for; <= 0: do not expand it.
  virtual double propagationLimit(double /*t*/, double /*best_cost*/) const {
    return std::numeric_limits<double>::infinity();
  }

  // keep[i] = whether candidate vertex i (column i of states, cost-to-come costs[i]) may join the
  // tree.
  virtual void includeBatch(double best_cost, ConstStateBatch states, std::span<const double> costs,
                            std::span<std::uint8_t> keep) {
    (void)best_cost, (void)states, (void)costs;
    std::fill(keep.begin(), keep.end(), std::uint8_t{1});
  }

  // Whether the planner re-decides the active tree vertices with includeBatch after every
  // improvement of the best cost. A rejected vertex is deactivated (SST's inactive state: never
  // selected again, kept while it has children or represents a witness), so that selection
  // spends its iterations on vertices that can still improve the solution.
  virtual bool recheckTreeOnImprovement() const { return false; }

  virtual StrategyCounters counters() const { return {}; }

  virtual PlannerFeatures plannerFeatures() const { return {}; }
  // A lower bound on the time from x to the goal set (obstacles ignored), +infinity when the
  // strategy knows none is reachable; 0 when it knows nothing. The planner orders its goal
  // connections by it and skips those that cannot improve the best cost.
  virtual double timeToGoalBound(const Eigen::Ref<const Eigen::VectorXd>& x) const {
    (void)x;
    return 0.0;
  }
};

}  // namespace tie
