// The planner side of an installed tie (tie::planners, tie::ompl): a problem built in code, planned
// with tie's batch-aware SST and TIE exploration, then handed to OMPL through tie's adapter and
// planned with OMPL's own SST. Exit status 0 iff every check holds.
#include <ompl/util/Console.h>

#include <Eigen/Dense>
#include <cstdio>

#include "tie/engine/problem.hpp"
#include "tie/engine/reach_library.hpp"
#include "tie/ompl/ompl_problem.hpp"
#include "tie/planners/plan_setup.hpp"

int main() {
  // Double integrator p'' = u, |u| <= 1, from rest at 0 to the ball of radius 0.3 around rest at 4
  // (about 4 s at best), no obstacles.
  tie::Problem problem;
  problem.name = "double_integrator";
  problem.system.A = (Eigen::MatrixXd(2, 2) << 0.0, 1.0, 0.0, 0.0).finished();
  problem.system.B = (Eigen::MatrixXd(2, 1) << 0.0, 1.0).finished();
  problem.system.c = Eigen::VectorXd::Zero(2);
  problem.system.controls = tie::ControlSet::makeBox(Eigen::VectorXd::Constant(1, -1.0),
                                                     Eigen::VectorXd::Constant(1, 1.0));
  problem.state_bounds.lower = Eigen::Vector2d(-2.0, -3.0);
  problem.state_bounds.upper = Eigen::Vector2d(6.0, 3.0);
  problem.start = Eigen::Vector2d(0.0, 0.0);
  problem.goal.center = Eigen::Vector2d(4.0, 0.0);
  problem.goal.radius = 0.3;
  tie::PlanConfig config;
  config.tie.horizon = 10.0;

  tie::PlanSetup plan_setup(problem, config);
  plan_setup.setStrategy("tie");
  plan_setup.settings().iterations = 20000;
  plan_setup.settings().batch = 16;
  const tie::PlanResult result = plan_setup.solve();
  const tie::ReachLibrary& library = *plan_setup.library();

  // The library's lower bound: the start is in B_k for some k <= ceil(cost / delta) (Alg. 2 keeps
  // the start of any solution), so a real solution cannot beat it by a grid step or more.
  const double bound = library.lowerBound(problem.start);
  int failures = 0;
  std::printf("BatchSST + tie: solved %d, cost %.3f s, library lower bound %.3f s, %llu vertices\n",
              int(result.solved), result.cost, bound,
              static_cast<unsigned long long>(result.stats.vertices));
  if (!result.solved || result.states.empty() || !problem.goal.contains(result.states.back())) {
    std::fprintf(stderr, "tie_consumer_planner: FAILED: no path into the goal\n");
    ++failures;
  } else if (!(bound >= 0.0 && result.cost > bound - library.delta())) {
    std::fprintf(stderr, "tie_consumer_planner: FAILED: cost below the library's lower bound\n");
    ++failures;
  }

  // The same problem through OMPL: tie's state space, propagation and time objective.
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);  // no line per improvement
  const auto setup = tie::ompl_adapter::makeSimpleSetup(problem, config.planner);
  setup->setPlanner(tie::ompl_adapter::makeOmplSst(setup, config.planner));
  const bool exact = setup->solve(2.0) == ompl::base::PlannerStatus::EXACT_SOLUTION;
  const unsigned space = setup->getStateSpace()->getDimension();
  std::printf("OMPL SST through tie::ompl: state space dimension %u, exact solution %d\n", space,
              int(exact));
  if (space != 3 || !exact) {
    std::fprintf(stderr,
                 "tie_consumer_planner: FAILED: the OMPL problem (n + 1 = 3 coordinates) "
                 "was not solved exactly in 2 s\n");
    ++failures;
  }
  if (failures) return 1;
  std::printf("tie_consumer_planner: all checks passed\n");
  return 0;
}
