#include "solution_report.hpp"

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/goals/GoalRegion.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/PlannerData.h>
#include <ompl/util/Console.h>

#include <memory>
#include <utility>

#include "tie/planners/propagator.hpp"

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace tie::ompl_adapter {
namespace {

// The states at the ends of the plan's controls (the start first), time = cost-to-come.
std::vector<StatePtr> segmentStates(const SpaceConversion& spaces, const PlanResult& plan) {
  std::vector<StatePtr> out;
  std::size_t k = 0;
  double t = 0.0;
  auto push = [&] {
    out.push_back(spaces.allocState());
    spaces.writeState(plan.states[k], t, out.back().get());
  };
  push();
  for (const auto& c : plan.controls) {
    k += std::size_t(c.steps);
    t += c.steps * plan.step;
    push();
  }
  return out;
}

// The plan as a PathControl: one segment per control, states at the segment ends.
std::shared_ptr<oc::PathControl> pathOf(const ob::SpaceInformationPtr& si,
                                        const SpaceConversion& spaces, const PlanResult& plan) {
  auto path = std::make_shared<oc::PathControl>(si);
  const std::vector<StatePtr> states = segmentStates(spaces, plan);
  const ControlPtr u = spaces.allocControl();
  for (std::size_t i = 0; i < plan.controls.size(); ++i) {
    spaces.writeControl(plan.controls[i].u, u.get());
    path->append(states[i].get(), u.get(), plan.controls[i].steps * plan.step);
  }
  path->append(states.back().get());
  return path;
}

// The tree path to vertex v as a plan (states at every step, re-simulated like the planner's).
PlanResult planTo(const SearchTree& tree, const Problem& problem, double step, VertexId v) {
  std::vector<VertexId> chain;
  for (VertexId u = v; tree.parent(u) != kNoVertex; u = tree.parent(u)) chain.push_back(u);
  PlanResult plan;
  plan.step = step;
  plan.states.push_back(problem.start);
  const LinearPropagator propagator(problem.system, plan.step);
  Eigen::VectorXd a = problem.start, b(a.size());
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    plan.controls.push_back({tree.control(*it), tree.steps(*it)});
    for (int s = 0; s < tree.steps(*it); ++s) {
      propagator.step(a, tree.control(*it), b);
      std::swap(a, b);
      plan.states.push_back(a);
    }
  }
  plan.cost = tree.cost(v);
  return plan;
}

}  // namespace

SolutionReport::SolutionReport(const ob::Planner& planner, SpaceConversion spaces)
    : planner_(&planner), spaces_(std::move(spaces)) {}

void SolutionReport::improved(const PlanResult& best) const {
  if (const auto& callback = planner_->getProblemDefinition()->getIntermediateSolutionCallback()) {
    // From the end back to the start, as OMPL's SST reports its solutions.
    const std::vector<StatePtr> states = segmentStates(spaces_, best);
    std::vector<const ob::State*> view;
    for (auto it = states.rbegin(); it != states.rend(); ++it) view.push_back(it->get());
    callback(planner_, view, ob::Cost(best.cost));
  }
}

void SolutionReport::addSolution(const PlanResult& plan, bool approximate,
                                 double difference) const {
  const ob::ProblemDefinitionPtr& pdef = planner_->getProblemDefinition();
  ob::PlannerSolution solution(pathOf(planner_->getSpaceInformation(), spaces_, plan));
  solution.setPlannerName(planner_->getName());
  if (approximate) solution.setApproximate(difference);
  if (pdef->hasOptimizationObjective()) {
    const auto& objective = pdef->getOptimizationObjective();
    solution.setOptimized(objective, ob::Cost(plan.cost),
                          !approximate && objective->isSatisfied(ob::Cost(plan.cost)));
  }
  pdef->addSolutionPath(solution);
}

ob::PlannerStatus SolutionReport::report(const PlanResult& best, const SearchTree& tree,
                                         const Problem& problem, double step) {
  const ob::ProblemDefinitionPtr& pdef = planner_->getProblemDefinition();
  const ob::Goal* goal = pdef->getGoal().get();
  if (best.solved) {
    const StatePtr end = spaces_.allocState();
    spaces_.writeState(best.states.back(), best.cost, end.get());
    double difference = 0.0;
    const bool exact = goal->isSatisfied(end.get(), &difference);
    if (!exact)
      OMPL_WARN("%s: the path ends in the goal ball but the goal region rejects it",
                planner_->getName().c_str());
    if (best.cost < reported_cost_ || pdef->getSolutionCount() == 0) {
      addSolution(best, !exact, difference);
      reported_cost_ = best.cost;
    }
    return {true, !exact};
  }
  // No solution yet: the tree vertex nearest the goal, as OMPL's SST reports.
  const auto* region = dynamic_cast<const ob::GoalRegion*>(goal);  // checked by addQuery
  const StatePtr s = spaces_.allocState();
  VertexId nearest = kNoVertex;
  double nearest_distance = kNoSolution;
  for (VertexId v = 1; v < tree.capacity(); ++v) {
    if (!tree.alive(v)) continue;
    spaces_.writeState(tree.state(v), tree.cost(v), s.get());
    const double d = region->distanceGoal(s.get());
    if (d < nearest_distance) nearest_distance = d, nearest = v;
  }
  if (nearest == kNoVertex) return ob::PlannerStatus::TIMEOUT;
  if (nearest_distance < reported_difference_ || pdef->getSolutionCount() == 0) {
    addSolution(planTo(tree, problem, step, nearest), true, nearest_distance);
    reported_difference_ = nearest_distance;
  }
  return {true, true};
}

void addTree(const SearchTree& tree, double step, const ob::Goal* goal,
             const SpaceConversion& spaces, ob::PlannerData& data, std::vector<StatePtr>& states,
             std::vector<ControlPtr>& controls) {
  std::vector<unsigned> index(std::size_t(tree.capacity()), ob::PlannerData::INVALID_INDEX);
  for (VertexId v = 0; v < tree.capacity(); ++v) {
    if (!tree.alive(v)) continue;
    states.push_back(spaces.allocState());
    ob::State* s = states.back().get();
    spaces.writeState(tree.state(v), tree.cost(v), s);
    const ob::PlannerDataVertex vertex(s);
    if (v == 0) {
      index[v] = data.addStartVertex(vertex);
    } else if (goal && goal->isSatisfied(s)) {
      index[v] = data.addGoalVertex(vertex);
    } else {
      index[v] = data.addVertex(vertex);
    }
  }
  for (VertexId v = 1; v < tree.capacity(); ++v) {
    if (!tree.alive(v)) continue;
    const unsigned from = index[tree.parent(v)], to = index[v];
    if (data.hasControls()) {
      controls.push_back(spaces.allocControl());
      spaces.writeControl(tree.control(v), controls.back().get());
      data.addEdge(from, to,
                   oc::PlannerDataEdgeControl(controls.back().get(), tree.steps(v) * step));
    } else {
      data.addEdge(from, to);
    }
  }
}

}  // namespace tie::ompl_adapter
