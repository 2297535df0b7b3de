#include "tie/frontend/plan_request.hpp"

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

}  // namespace tie::frontend
