#pragma once
// A `tie plan` run as its arguments describe it, shared by the CLI and the Python module's
// tie.plan, so that the same arguments assemble the same run (and, for a fixed seed and iteration
// budget, the same plan) in both: the strategy and its options, the library's directions, the
// budget (iterations, or seconds: 5 when neither is given), seed, threads and batch size.
#include <cstdint>
#include <optional>
#include <string>

#include "tie/engine/problem.hpp"
#include "tie/planners/plan_setup.hpp"
#include "tie/planners/strategy_registry.hpp"

namespace tie::frontend {

struct PlanRequest {
  std::string strategy;           // a name of the strategy registry
  StrategyOptions options;        // for that strategy
  std::optional<int> directions;  // the library's direction-tight ellipsoids; unset: the problem's
  std::optional<std::uint64_t> iterations;  // budget in samples, or
  std::optional<double> time;               // seconds (neither: 5 s)
  std::uint64_t seed = 1;
  int threads = 1;
  int batch = 1;
};

// The PlanSetup of the request, not yet set up (InputError for an unknown strategy).
PlanSetup makePlanSetup(const Problem& problem, const PlanRequest& request);

}  // namespace tie::frontend
