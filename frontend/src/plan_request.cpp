#include "tie/frontend/plan_request.hpp"

namespace tie::frontend {

PlanSetup makePlanSetup(const Problem& problem, const PlanRequest& request) {
  PlanSetup setup(problem);
  setup.setStrategy(request.strategy, request.options);
  ReachOptions reach = ReachOptions::fromProblem(problem);
  if (request.directions) reach.directions = *request.directions;
  setup.setReachOptions(reach);
  SstSettings& settings = setup.settings();
  settings.seed = request.seed;
  settings.threads = request.threads;
  settings.batch = request.batch;
  if (request.iterations) {
    settings.iterations = *request.iterations;
  } else {
    settings.time_limit = request.time ? *request.time : 5.0;
  }
  return setup;
}

}  // namespace tie::frontend
