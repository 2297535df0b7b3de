#include "tie/ompl/ompl_problem.hpp"

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/control/planners/sst/SST.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>

#include <cmath>
#include <limits>

#include "tie/engine/ball_sampler.hpp"
#include "tie/engine/zero_order_hold.hpp"
#include "tie/planners/problem_validity_checker.hpp"

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace tie::ompl_adapter {
namespace {

// R^(n+1) whose last coordinate is time: the distance uses the first n coordinates only.
class TimedStateSpace : public ob::RealVectorStateSpace {
 public:
  explicit TimedStateSpace(int n) : ob::RealVectorStateSpace(n + 1), n_(n) {}
  double distance(const ob::State* a, const ob::State* b) const override {
    const double* x = a->as<StateType>()->values;
    const double* y = b->as<StateType>()->values;
    double s = 0.0;
    for (int i = 0; i < n_; ++i) s += (x[i] - y[i]) * (x[i] - y[i]);
    return std::sqrt(s);
  }

 private:
  int n_;
};

class LinearStatePropagator : public oc::StatePropagator {
 public:
  LinearStatePropagator(const oc::SpaceInformationPtr& si, const Problem& p, double step)
      : oc::StatePropagator(si),
        system_(p.system),
        n_(p.dimension()),
        m_(p.system.controlDimension()),
        zoh_(p.system, step) {}
  void propagate(const ob::State* state, const oc::Control* control, double duration,
                 ob::State* result) const override {
    const double* x = state->as<ob::RealVectorStateSpace::StateType>()->values;
    const double* u = control->as<oc::RealVectorControlSpace::ControlType>()->values;
    double* y = result->as<ob::RealVectorStateSpace::StateType>()->values;
    const Eigen::Map<const Eigen::VectorXd> xv(x, n_), uv(u, m_);
    // SST propagates one step at a time (propagateWhileValid); other durations get their own hold.
    const Eigen::VectorXd next = std::abs(duration - zoh_.dt) < 1e-12
                                     ? zoh_.apply(xv, uv)
                                     : ZeroOrderHold(system_, duration).apply(xv, uv);
    const double t = x[n_];
    for (int i = 0; i < n_; ++i) y[i] = next[i];
    y[n_] = t + duration;
  }

 private:
  LinearSystem system_;
  int n_, m_;
  ZeroOrderHold zoh_;
};

class ModelValidityChecker : public ob::StateValidityChecker {
 public:
  ModelValidityChecker(const ob::SpaceInformationPtr& si, const Problem& p)
      : ob::StateValidityChecker(si), checker_(p), n_(p.dimension()) {}
  bool isValid(const ob::State* state) const override {
    const double* x = state->as<ob::RealVectorStateSpace::StateType>()->values;
    return checker_.isValid(Eigen::Map<const Eigen::VectorXd>(x, n_));
  }

 private:
  ProblemValidityChecker checker_;
  int n_;
};

class GoalBall : public ob::GoalSampleableRegion {
 public:
  GoalBall(const ob::SpaceInformationPtr& si, const tie::GoalRegion& goal, const Box& bounds, int n)
      : ob::GoalSampleableRegion(si), goal_(goal), bounds_(bounds), n_(n), rng_(0x90a1, 0) {
    setThreshold(goal.radius);
  }
  double distanceGoal(const ob::State* state) const override {
    const double* x = state->as<ob::RealVectorStateSpace::StateType>()->values;
    return goal_.centerDistance(Eigen::Map<const Eigen::VectorXd>(x, n_));
  }
  void sampleGoal(ob::State* state) const override {
    const Eigen::VectorXd in_ball =
        goal_.center + goal_.radius * sampleUnitBall(rng_, int(goal_.center.size()));
    // A goal on some coordinates: the others uniform in the state bounds.
    Eigen::VectorXd rest(n_);
    if (goal_.partial()) {
      for (int i = 0; i < n_; ++i)
        rest[i] = bounds_.lower[i] + rng_.uniform() * (bounds_.upper[i] - bounds_.lower[i]);
    }
    const Eigen::VectorXd x = goal_.embed(rest, in_ball);
    double* y = state->as<ob::RealVectorStateSpace::StateType>()->values;
    for (int i = 0; i < n_; ++i) y[i] = x[i];
    y[n_] = 0.0;
  }
  unsigned int maxSampleCount() const override { return std::numeric_limits<unsigned>::max(); }

 private:
  tie::GoalRegion goal_;
  Box bounds_;
  int n_;
  mutable RandomStream rng_;
};

// Time cost: the motion cost is the difference of the time coordinates.
class TimeObjective : public ob::OptimizationObjective {
 public:
  TimeObjective(const ob::SpaceInformationPtr& si, int n) : ob::OptimizationObjective(si), n_(n) {
    description_ = "Time";
  }
  ob::Cost stateCost(const ob::State*) const override { return identityCost(); }
  ob::Cost motionCost(const ob::State* a, const ob::State* b) const override {
    return ob::Cost(b->as<ob::RealVectorStateSpace::StateType>()->values[n_] -
                    a->as<ob::RealVectorStateSpace::StateType>()->values[n_]);
  }

 private:
  int n_;
};

}  // namespace

Eigen::VectorXd modelState(const ob::State* state, int dimension) {
  const double* x = state->as<ob::RealVectorStateSpace::StateType>()->values;
  return Eigen::Map<const Eigen::VectorXd>(x, dimension);
}

std::shared_ptr<oc::SimpleSetup> makeSimpleSetup(const Problem& p, const PlannerParams& planner) {
  const int n = p.dimension(), m = p.system.controlDimension();
  auto space = std::make_shared<TimedStateSpace>(n);
  ob::RealVectorBounds sb(n + 1);
  for (int i = 0; i < n; ++i)
    sb.setLow(i, p.state_bounds.lower[i]), sb.setHigh(i, p.state_bounds.upper[i]);
  sb.setLow(n, 0.0);
  sb.setHigh(n, 1e6);
  space->setBounds(sb);
  auto cspace = std::make_shared<oc::RealVectorControlSpace>(space, m);
  ob::RealVectorBounds cb(m);
  const Eigen::VectorXd lo =
      p.system.controls.kind == ControlSet::Kind::box
          ? p.system.controls.lower
          : Eigen::VectorXd(p.system.controls.center.array() - p.system.controls.radius());
  const Eigen::VectorXd hi =
      p.system.controls.kind == ControlSet::Kind::box
          ? p.system.controls.upper
          : Eigen::VectorXd(p.system.controls.center.array() + p.system.controls.radius());
  for (int i = 0; i < m; ++i) cb.setLow(i, lo[i]), cb.setHigh(i, hi[i]);
  cspace->setBounds(cb);

  auto setup = std::make_shared<oc::SimpleSetup>(cspace);
  const oc::SpaceInformationPtr& si = setup->getSpaceInformation();
  si->setStatePropagator(std::make_shared<LinearStatePropagator>(si, p, planner.step));
  si->setStateValidityChecker(std::make_shared<ModelValidityChecker>(si, p));
  si->setPropagationStepSize(planner.step);
  si->setMinMaxControlDuration(planner.min_steps, planner.max_steps);
  ob::ScopedState<> start(space);
  for (int i = 0; i < n; ++i) start[i] = p.start[i];
  start[n] = 0.0;
  setup->setStartState(start);
  setup->setGoal(std::make_shared<GoalBall>(si, p.goal, p.state_bounds, n));
  setup->getProblemDefinition()->setOptimizationObjective(std::make_shared<TimeObjective>(si, n));
  return setup;
}

void configureOmplSst(oc::SST& sst, const PlannerParams& planner) {
  sst.setSelectionRadius(planner.selection_radius);
  sst.setPruningRadius(planner.pruning_radius);
  sst.setGoalBias(planner.goal_bias);
}

ob::PlannerPtr makeOmplSst(const std::shared_ptr<oc::SimpleSetup>& setup,
                           const PlannerParams& planner) {
  auto sst = std::make_shared<oc::SST>(setup->getSpaceInformation());
  configureOmplSst(*sst, planner);
  return sst;
}

}  // namespace tie::ompl_adapter
