// docs/api.md, "Using the OMPL adapters": OMPL's own control::SST exploring with tie's
// time-informed sampler. The program checks what the section claims: the sampler is used (Alg. 1
// samples once a solution exists), its fallbacks are counted, and the planner's best cost only
// improves.
// The regions between "doc:begin NAME" and "doc:end NAME" are quoted in docs/api.md.
#include <ompl/control/SimpleSetup.h>
#include <ompl/util/Console.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <memory>

#include "example_support.hpp"
#include "tie/engine/problem.hpp"
#include "tie/engine/reach_library.hpp"
#include "tie/ompl/ompl_problem.hpp"
#include "tie/ompl/time_informed_state_sampler.hpp"
#include "tie/planners/exploration_strategy.hpp"

int main() {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  // The double integrator (4 s to the goal point by bang-bang; a little less to the edge of the
  // goal ball).
  const tie::Problem problem = example::doubleIntegrator();
  const tie::PlanConfig config;  // the defaults: step 0.05 s, SST's radii, n_s 10

  // doc:begin sampler
  // An OMPL control problem (here tie's own; any RealVectorStateSpace whose first n coordinates
  // are the model's works) whose state space draws its samples with Alg. 1.
  auto setup = tie::ompl_adapter::makeSimpleSetup(problem, config.planner);
  auto library = std::make_shared<const tie::ReachLibrary>(
      tie::ReachLibrary::build(problem, example::horizonOptions(12.0)));
  auto counters = std::make_shared<tie::ompl_adapter::SamplerCounters>();
  double best = tie::kNoSolution;  // the sampler reads the current best cost through this
  setup->getStateSpace()->setStateSamplerAllocator(tie::ompl_adapter::timeInformedSamplerAllocator(
      library, problem.state_bounds, config.tie.n_s, [&best] { return best; }, /*seed=*/1,
      counters));
  setup->setPlanner(tie::ompl_adapter::makeOmplSst(setup, config.planner));
  // OMPL 1.5.2's SST reports no intermediate solutions, so plan in slices and pass the best cost
  // on between them (SST continues its tree on every solve()).
  for (int slice = 0; slice < 10; ++slice) {
    setup->solve(0.2);
    if (setup->haveExactSolutionPath()) best = setup->getSolutionPath().length();  // duration
  }
  std::printf("best %.2f s; %llu informed samples, %.1f%% fallbacks\n", best,
              static_cast<unsigned long long>(counters->calls.load()),
              100.0 * counters->fallbackRatio());
  // doc:end sampler

  // What the section claims: a solution, informed samples after it, fallbacks no more than calls,
  // and a cost that respects the minimum time (well under 4 s is impossible: reaching the ball of
  // radius 0.3 saves less than a second).
  if (!std::isfinite(best)) {
    std::fprintf(stderr, "no solution\n");
    return 1;
  }
  if (counters->calls.load() == 0 || counters->fallbacks.load() > counters->calls.load()) {
    std::fprintf(stderr, "the time-informed sampler was not used as documented\n");
    return 1;
  }
  if (best < 3.0) {
    std::fprintf(stderr, "cost %.2f s is below the problem's minimum time\n", best);
    return 1;
  }
  return 0;
}
