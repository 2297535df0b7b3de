#include "tie/frontend/plan_request.hpp"

#include <chrono>

namespace tie::frontend {

PlanSetup makePlanSetup(const Problem& problem, const PlanConfig& config,
                        const PlanRequest& request) {
  PlanSetup setup(problem, config);
  setup.setStrategy(request.strategy, request.options);
  for (const auto& [name, value] : request.parameters) setup.setParameter(name, value);
  SstSettings& settings = setup.settings();
  settings.seed = request.seed;
  settings.threads = request.threads;
  settings.batch = request.batch;
  if (request.iterations) {
    settings.iterations = *request.iterations;
  } else {
    settings.time_limit = request.time ? *request.time : kDefaultSeconds;
  }
  return setup;
}

PlanRun runPlan(PlanSetup& setup,
                const std::function<void(BatchSST& planner, double setup_seconds)>& attach) {
  PlanRun run;
  const auto start = std::chrono::steady_clock::now();
  setup.setup();
  run.setup_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (attach) attach(setup.planner(), run.setup_seconds);
  run.result = setup.solve();
  return run;
}

}  // namespace tie::frontend
