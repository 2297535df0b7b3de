#include "space_conversions.hpp"

#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>

#include "tie/engine/input_error.hpp"
#include "tie/engine/limits.hpp"
#include "tie/engine/problem_file.hpp"

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace tie::ompl_adapter {
namespace {
using RealState = ob::RealVectorStateSpace::StateType;
using RealControl = oc::RealVectorControlSpace::ControlType;

ob::ScopedState<> zeroState(const ob::SpaceInformationPtr& si) {
  ob::ScopedState<> s(si->getStateSpace());
  for (unsigned i = 0; i < si->getStateDimension(); ++i) s[i] = 0.0;
  return s;
}
}  // namespace

void throwPlannerError(const std::string& planner_name, const std::string& what) {
  throw ompl::Exception(planner_name + ": " + what);
}

SpaceConversion::SpaceConversion(const oc::SpaceInformation& si, int n)
    : si_(&si), n_(n), time_coordinate_(static_cast<int>(si.getStateDimension()) == n + 1) {}

StatePtr SpaceConversion::allocState() const {
  return StatePtr(si_->allocState(), StateDeleter{si_});
}

ControlPtr SpaceConversion::allocControl() const {
  return ControlPtr(si_->allocControl(), ControlDeleter{si_});
}

void SpaceConversion::writeState(const Eigen::Ref<const Eigen::VectorXd>& x, double t,
                                 ob::State* s) const {
  double* v = s->as<RealState>()->values;
  std::copy_n(x.data(), x.size(), v);
  if (time_coordinate_) v[x.size()] = t;
}

Eigen::VectorXd SpaceConversion::readState(const ob::State* s) const {
  return Eigen::Map<const Eigen::VectorXd>(s->as<RealState>()->values, n_);
}

void SpaceConversion::writeControl(const Eigen::Ref<const Eigen::VectorXd>& u,
                                   oc::Control* c) const {
  std::copy_n(u.data(), u.size(), c->as<RealControl>()->values);
}

Problem problemFromSpaces(const oc::SpaceInformation& si, const ProblemConfig& config,
                          const std::string& planner_name) {
  auto fail = [&](const std::string& what) { throwPlannerError(planner_name, what); };
  if (!config.model) fail("no linear model: call setLinearModel(A, B, c)");
  const LinearModel& md = *config.model;
  try {
    validateDynamics(LinearSystem{md.A, md.B, md.c, {}}, planner_name);
  } catch (const InputError& e) {
    throw ompl::Exception(e.what());
  }
  const int n = static_cast<int>(md.A.rows());
  const auto* space = dynamic_cast<const ob::RealVectorStateSpace*>(si.getStateSpace().get());
  if (!space) fail("the state space must be a RealVectorStateSpace");
  const int dim = static_cast<int>(space->getDimension());
  if (dim != n && dim != n + 1)
    fail("the state space has dimension " + std::to_string(dim) + "; the model has " +
         std::to_string(n) + " states (n, or n + 1 with a time coordinate)");
  const auto* cspace = dynamic_cast<const oc::RealVectorControlSpace*>(si.getControlSpace().get());
  if (!cspace) fail("the control space must be a RealVectorControlSpace");
  const int m = static_cast<int>(md.B.cols());
  if (static_cast<int>(cspace->getDimension()) != m)
    fail("the control space has dimension " + std::to_string(cspace->getDimension()) + "; B has " +
         std::to_string(m) + " columns");

  Problem p;
  p.name = "ompl";
  p.description = "an OMPL control problem planned by " + planner_name;
  p.system.A = md.A;
  p.system.B = md.B;
  p.system.c = md.c;
  const ob::RealVectorBounds& sb = space->getBounds();
  p.state_bounds.lower.resize(n);
  p.state_bounds.upper.resize(n);
  for (int i = 0; i < n; ++i) {
    p.state_bounds.lower[i] = sb.low[i];
    p.state_bounds.upper[i] = sb.high[i];
    if (!std::isfinite(sb.low[i]) || !std::isfinite(sb.high[i]) || !(sb.low[i] < sb.high[i]))
      fail("state bounds must be finite with low < high (coordinate " + std::to_string(i) + ")");
  }
  const ob::RealVectorBounds& cb = cspace->getBounds();
  Eigen::VectorXd lo(m), hi(m);
  for (int i = 0; i < m; ++i) {
    lo[i] = cb.low[i];
    hi[i] = cb.high[i];
    if (!std::isfinite(lo[i]) || !std::isfinite(hi[i]) || !(lo[i] <= hi[i]))
      fail("control bounds must be finite with low <= high (control " + std::to_string(i) + ")");
  }
  p.system.controls = ControlSet::makeBox(lo, hi);
  return p;
}

PlanConfig planConfigFromSpaces(const oc::SpaceInformation& si, const ProblemConfig& config,
                                const std::string& planner_name) {
  PlanConfig c = config.plan;
  c.planner.step = si.getPropagationStepSize();
  const unsigned lo = si.getMinControlDuration(), hi = si.getMaxControlDuration();
  if (!(c.planner.step > 0.0))
    throwPlannerError(planner_name, "the propagation step size must be > 0");
  if (lo < 1 || hi < lo || hi > unsigned(limits::kStepsPerControl.max))
    throwPlannerError(planner_name, "control durations must satisfy 1 <= min <= max <= " +
                                        std::to_string(limits::kStepsPerControl.max) + " steps");
  c.planner.min_steps = static_cast<int>(lo);
  c.planner.max_steps = static_cast<int>(hi);
  return c;
}

ob::PlannerStatus addQuery(const ob::ProblemDefinitionPtr& pdef, const oc::SpaceInformation& si,
                           const ProblemConfig& config, const std::string& planner_name, bool log,
                           Problem& p) {
  const char* name = planner_name.c_str();
  if (!pdef || pdef->getStartStateCount() == 0) {
    if (log) OMPL_ERROR("%s: no start state", name);
    return ob::PlannerStatus::INVALID_START;
  }
  if (log && pdef->getStartStateCount() > 1)
    OMPL_WARN("%s: %u start states; planning from the first", name, pdef->getStartStateCount());
  const SpaceConversion spaces(si, p.dimension());
  p.start = spaces.readState(pdef->getStartState(0));
  const auto* region = dynamic_cast<const ob::GoalRegion*>(pdef->getGoal().get());
  if (!region) {
    if (log) OMPL_ERROR("%s: the goal must be an ompl::base::GoalRegion", name);
    return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
  }
  p.goal.indices = config.goal_indices;
  if (config.goal_center) {
    if (!p.goal.partial() && config.goal_center->size() != p.dimension())
      throwPlannerError(planner_name, "the goal centre must have n coordinates");
    if (p.goal.partial() && config.goal_center->size() != Eigen::Index(p.goal.indices.size()))
      throwPlannerError(planner_name,
                        "the goal centre must have one coordinate per goal index (setGoalIndices)");
    p.goal.center = *config.goal_center;
  } else if (p.goal.partial()) {
    if (log) OMPL_ERROR("%s: a goal on some coordinates needs its centre: setGoalCenter()", name);
    return ob::PlannerStatus::INVALID_GOAL;
  } else if (const auto* gs = dynamic_cast<const ob::GoalState*>(region); gs && gs->getState()) {
    p.goal.center = spaces.readState(gs->getState());
  } else {
    if (log)
      OMPL_ERROR("%s: the goal is not a GoalState: give its centre with setGoalCenter()", name);
    return ob::PlannerStatus::INVALID_GOAL;
  }
  p.goal.radius = region->getThreshold();
  return ob::PlannerStatus::UNKNOWN;
}

OmplValidity::OmplValidity(ob::SpaceInformationPtr si, int n, bool thread_safe)
    : si_(std::move(si)), n_(n), thread_safe_(thread_safe), scratch_(zeroState(si_)) {}

bool OmplValidity::isValid(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  ob::State* s = scratch_.local().get();
  std::copy_n(x.data(), n_, s->as<RealState>()->values);
  if (thread_safe_) return si_->isValid(s);
  const std::lock_guard<std::mutex> lock(mutex_);
  return si_->isValid(s);
}

}  // namespace tie::ompl_adapter
