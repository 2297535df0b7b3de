#pragma once
// Stable Sparse RRT (Li, Littlefield and Bekris 2016) for time cost, batch-aware: rounds of B
// slots, the extensions of a round in parallel, everything else in slot order. The round, step
// by step, is described once, in docs/architecture.md ("One planner round, as data"); what the
// planner promises (determinism for any thread count, real pruning, the tree recheck, steering)
// is in docs/planner.md.
#include <Eigen/Dense>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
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
  // A vertex cap below the table's (limits::kVertices and kTreeBytes), e.g. for a memory budget
  // of the caller's; the run stops, PlanResult::stopped says why, before a round could pass it.
  std::optional<std::size_t> max_vertices;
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
  // Exact steering (PlannerFeatures): goal connections and refinements tried and those that gave
  // a better path, those an obstacle blocked (the LP's controls left the valid states), and the
  // LPs they solved.
  std::uint64_t steer_attempts = 0, steer_found = 0, steer_blocked = 0, steer_lps = 0;
  std::uint64_t goal_connections = 0, refinements = 0;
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
  // Why the run ended before its budget, if it did ("" otherwise): the vertex cap.
  std::string stopped;
};

class BatchSST {
 public:
  // The checks of the constructor that need no validity checker or strategy: the budget, batch
  // and thread count (limits.hpp), the problem (validateProblem) and the planner parameters
  // (PlannerParams::validate); InputError naming the value.
  static void checkInputs(const Problem& problem, const SstSettings& settings);
  // The memory a vertex takes with its witness and index entries, about: what the vertex cap
  // (limits::kVertices, kTreeBytes) is computed from.
  static std::size_t vertexBytes(int n, int m);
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
