#pragma once
// One way to assemble a planner run, in the spirit of OMPL's SimpleSetup: from a Problem, its
// PlanConfig and a strategy choice it builds what a run needs and runs it.
//
//   tie::ProblemFile file = tie::loadProblemFile("problems/quadrotor.yaml");
//   tie::PlanSetup setup(file.problem, file.config);  // the file's suggested configuration
//   setup.config().planner.step = 0.1;   // any parameter, as a struct or by name
//   setup.setParameter("n_s", 20);
//   setup.setStrategy("tie");            // a row of the strategy registry, with its options
//   setup.settings().iterations = 20000; // budget, seed, batch, threads, clock, stop predicate
//   const tie::PlanResult result = setup.solve();
//
// What it builds, in setup() (solve() calls it when needed):
//   * the reachability library, when the strategy uses one, from reachOptions() (default:
//     ReachOptions::fromParams(config().tie)). It is kept across runs and across setProblem() as
//     long as what it was built from (dynamics, control set, start, goal, options) is unchanged,
//     so repeated runs (benchmarks, an OMPL planner's solve calls) pay for it once;
//   * the validity checker: the problem's own (ProblemValidityChecker), or the one the caller
//     gave with setValidityChecker;
//   * the strategy (a fresh one per run) and the BatchSST planner, with the planner parameters of
//     config().planner.
// solve() continues the current run when called again; clear() ends it (the next solve() starts
// a new tree with the same seed). Changing the problem, the configuration, the strategy or the
// reachability options ends the current run too. This is the only place outside the tests that
// constructs a BatchSST.
#include <memory>
#include <string_view>

#include "tie/engine/plan_config.hpp"
#include "tie/engine/problem.hpp"
#include "tie/engine/reach_library.hpp"
#include "tie/planners/batch_sst.hpp"
#include "tie/planners/exploration_strategy.hpp"
#include "tie/planners/state_validity_checker.hpp"
#include "tie/planners/strategy_registry.hpp"

namespace tie {

class PlanSetup {
 public:
  // The strategy is the registry's default (defaultStrategy()) until setStrategy is called.
  explicit PlanSetup(Problem problem, PlanConfig config = {});
  ~PlanSetup();
  PlanSetup(PlanSetup&&) noexcept;
  PlanSetup& operator=(PlanSetup&&) noexcept;

  // A new problem ends the current run; the problem's own validity checker is rebuilt, the
  // library only if its inputs changed.
  void setProblem(Problem problem);
  const Problem& problem() const;

  // The configuration of the runs. As settings(), it is read when a run starts: a change takes
  // effect at the next run (after clear(), or setConfig(), which ends the current one).
  PlanConfig& config();
  const PlanConfig& config() const;
  void setConfig(const PlanConfig& config);
  // A parameter by name (configParameters(): "step", "n_s", ...), as OMPL's ParamSet sets one;
  // InputError for an unknown name. The value is checked with the whole configuration at
  // setup(); it takes effect at the next run.
  void setParameter(std::string_view name, double value);
  double parameter(std::string_view name) const;

  // A registry strategy by name (InputError for an unknown one) with its options, or a row of the
  // caller's own (e.g. a composition of parts of their own). Takes effect at the next run.
  void setStrategy(std::string_view name, const StrategyOptions& options = {});
  void setStrategy(StrategyInfo strategy, const StrategyOptions& options = {});
  const StrategyInfo& strategyInfo() const;
  const StrategyOptions& strategyOptions() const;

  // Overrides the library's options (method, substeps, ...), which otherwise follow
  // config().tie.
  void setReachOptions(const ReachOptions& options);
  ReachOptions reachOptions() const;
  // The library for the current problem and options, built on first use (null when the
  // strategy needs none and none was built).
  std::shared_ptr<const ReachLibrary> library();

  // Null: the problem's own checker (the default). Must be safe to call from several threads.
  void setValidityChecker(std::shared_ptr<const StateValidityChecker> checker);

  // Budget, seed, batch, threads, clock and stop predicate of the runs (settings().planner is
  // overwritten with config().planner when a run starts).
  SstSettings& settings();
  const SstSettings& settings() const;

  // Builds the library (if the strategy needs one), the validity checker, the strategy and the
  // planner, unless a run is in progress. Throws InputError for a bad setting, configuration or
  // problem (e.g. an invalid start), EngineError if the library cannot be built.
  void setup();
  bool isSetup() const;
  PlanResult solve();
  void clear();

  // The current run's planner and strategy (after setup()).
  BatchSST& planner();
  const BatchSST& planner() const;
  ExplorationStrategy& strategy();
  const StateValidityChecker& validityChecker() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tie
