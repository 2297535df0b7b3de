#pragma once
// A `tie plan` run as its arguments describe it, shared by the CLI and the Python module's
// tie.plan, so that the same arguments assemble the same run (and, for a fixed seed and iteration
// budget, the same plan) in both: the strategy and its options, configuration parameters by name
// over the problem file's suggested configuration, the budget (iterations, or seconds: 5 when
// neither is given), seed, threads and batch size.
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>

#include "tie/engine/plan_config.hpp"
#include "tie/engine/problem.hpp"
#include "tie/planners/plan_setup.hpp"
#include "tie/planners/strategy_registry.hpp"

namespace tie::frontend {

struct PlanRequest {
  std::string strategy = defaultStrategy();  // a name of the strategy registry
  StrategyOptions options;                   // for that strategy
  std::map<std::string, double> parameters;  // configParameters() by name, over the config given
  std::optional<std::uint64_t> iterations;   // budget in samples, or
  std::optional<double> time;                // seconds (neither: kDefaultSeconds)
  std::uint64_t seed = 1;
  int threads = 1;
  int batch = 1;
};

// The time budget of a run given neither iterations nor seconds.
inline constexpr double kDefaultSeconds = 5.0;

// The PlanSetup of the request for `problem` planned with `config` (e.g. the problem file's), not
// yet set up (InputError for an unknown strategy or parameter).
PlanSetup makePlanSetup(const Problem& problem, const PlanConfig& config,
                        const PlanRequest& request);

// A finished run as the front ends report it.
struct PlanRun {
  PlanResult result;
  // Wall seconds of PlanSetup::setup(), the reachability library's build above all. They are not
  // part of the time budget, which is the planner's own (a study compares planners on it), so
  // they are reported apart.
  double setup_seconds = 0.0;
  // The front end's stop predicate ended the run (a signal, Ctrl-C in Python) before its budget.
  bool interrupted = false;
};

// Sets the run up (timed: setup_seconds), hands the planner to `attach` (progress callbacks:
// it exists only now) together with setup_seconds, and plans.
PlanRun runPlan(PlanSetup& setup,
                const std::function<void(BatchSST& planner, double setup_seconds)>& attach = {});

}  // namespace tie::frontend
