#pragma once
// Stable Sparse RRT (Li, Littlefield and Bekris 2016) for time cost, batch-aware:
// each round draws B samples in one strategy call, selects B vertices (BestNear), propagates and
// validity-checks the B extensions in parallel (oneTBB), decides inclusion in one strategy call,
// then commits the candidates one by one in slot order with SST's witness logic and real pruning
// (a dominated vertex becomes inactive; childless inactive vertices are removed, up the tree).
// B = 1 is classic SST. For a fixed seed and iteration budget the result does not depend on the
// thread count: every random draw of slot i comes from streams keyed by (seed, iteration index).
#include <Eigen/Dense>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "tie/engine/plan_config.hpp"
#include "tie/engine/problem.hpp"
#include "tie/planners/exploration_strategy.hpp"
#include "tie/planners/plan_clock.hpp"
#include "tie/planners/propagator.hpp"
#include "tie/planners/search_tree.hpp"
#include "tie/planners/state_validity_checker.hpp"

namespace tie {

struct SstSettings {
  PlannerParams planner;  // PlanSetup sets it from its PlanConfig
  int batch = 1;          // limits::kBatch
  int threads = 1;        // limits::kThreads
  std::uint64_t seed = 1;
  std::optional<std::uint64_t> iterations;  // budget in samples; at least one budget is set
  std::optional<double> time_limit;         // seconds on `clock`
  ClockKind clock = ClockKind::wall;        // what time_limit and the progress times measure
  // Checked once per round, before it: the run stops when it returns true (e.g. an OMPL
  // PlannerTerminationCondition). It counts as a budget: with it, the other two may be unset.
  std::function<bool()> stop;
};

struct PlanControl {
  Eigen::VectorXd u;
  int steps = 0;
};

struct PlanStats {
  std::uint64_t iterations = 0;  // samples processed
  std::uint64_t vertices = 0;    // vertices in the tree at the end
  std::uint64_t active_vertices = 0;
  std::uint64_t candidates = 0;                // valid propagated candidate vertices
  std::uint64_t rejected_by_inclusion = 0;     // candidates the strategy refused
  std::uint64_t deactivated_by_inclusion = 0;  // tree vertices refused after an improvement
  std::uint64_t witnesses = 0;
  int threads = 1;
  int batch = 1;
  StrategyCounters counters;  // the strategy's own (ExplorationStrategy::counters)

  // The strategy's counter of that name, 0 if it reports none.
  std::uint64_t counter(std::string_view name) const {
    for (const auto& [key, value] : counters)
      if (key == name) return value;
    return 0;
  }
};

struct PlanResult {
  bool solved = false;
  double cost = kNoSolution;
  double step = 0.0;
  std::vector<PlanControl> controls;
  std::vector<Eigen::VectorXd> states;              // the start, then the state after every step
  std::vector<std::pair<double, double>> progress;  // (seconds, best cost) at every improvement
  PlanStats stats;
};

class BatchSST {
 public:
  // The checks of the constructor that need no validity checker or strategy: the budget, batch
  // and thread count (limits.hpp), the problem (validateProblem) and the planner parameters
  // (PlannerParams::validate); InputError naming the value.
  static void checkInputs(const Problem& problem, const SstSettings& settings);
  BatchSST(const Problem& problem, const StateValidityChecker& validity,
           ExplorationStrategy& strategy, SstSettings settings);
  ~BatchSST();
  BatchSST(const BatchSST&) = delete;
  BatchSST& operator=(const BatchSST&) = delete;

  // Runs until the iteration budget, the time limit or `stop`; may be called again to continue.
  PlanResult solve();

  // Called after every improvement of the best cost (e.g. OMPL's intermediate-solution callback).
  void onImprovement(std::function<void(const PlanResult&)> callback);
  // Called after every round with the iterations so far, the elapsed seconds and the best cost
  // (for progress lines).
  void onRound(std::function<void(std::uint64_t, double, double)> callback);

  const SearchTree& tree() const;
  double bestCost() const;
  // The counters so far (as solve() returns them), e.g. for a study's snapshots from onRound.
  PlanStats stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tie
