#pragma once
// A tie Problem as an OMPL control problem, so that OMPL's own planners (control::SST above all)
// run on exactly our propagation, validity checking and time cost:
//   * states: RealVectorStateSpace of dimension n + 1, the last coordinate carrying elapsed time;
//     the distance ignores it (L2 on the n model coordinates, as our planner);
//   * controls: RealVectorControlSpace with the control box (an ellipsoidal U is sampled
//     uniformly by its own control sampler);
//   * propagation: the exact zero-order hold of the linear model for OMPL's step (and time +=
//   step);
//   * validity: tie::ProblemValidityChecker (bounds, state boxes, FCL workspace);
//   * goal: a GoalSampleableRegion, distance ||x - x_g|| with threshold = radius, goal samples
//     uniform in the ball (for SST's goal bias);
//   * cost: an objective whose motion cost is the time difference.
#include <ompl/control/SimpleSetup.h>
#include <ompl/control/planners/sst/SST.h>

#include <memory>

#include "tie/engine/plan_config.hpp"
#include "tie/engine/problem.hpp"

namespace tie::ompl_adapter {

// Builds the SimpleSetup (start, goal; propagation step and control durations from `planner`,
// e.g. a problem file's suggested PlanConfig::planner). The problem must outlive the setup.
std::shared_ptr<ompl::control::SimpleSetup> makeSimpleSetup(const Problem& problem,
                                                            const PlannerParams& planner);

// Gives an OMPL control::SST (or a subclass) the selection radius, pruning radius and goal bias
// of `planner`.
void configureOmplSst(ompl::control::SST& sst, const PlannerParams& planner);

// OMPL's control::SST configured with configureOmplSst.
ompl::base::PlannerPtr makeOmplSst(const std::shared_ptr<ompl::control::SimpleSetup>& setup,
                                   const PlannerParams& planner);

// The model coordinates of an OMPL state of the setup's space (drops the time coordinate).
Eigen::VectorXd modelState(const ompl::base::State* state, int dimension);

}  // namespace tie::ompl_adapter
