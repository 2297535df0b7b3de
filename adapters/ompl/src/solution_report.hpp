#pragma once
// TimeInformedSST's results in OMPL's terms (an implementation detail of the adapter, not
// installed): a run's solutions as control::PathControl added to the problem definition and given
// to its intermediate-solution callback, the search tree as PlannerData.
#include <ompl/base/Planner.h>
#include <ompl/base/PlannerData.h>

#include <vector>

#include "space_conversions.hpp"
#include "tie/engine/problem.hpp"
#include "tie/planners/batch_sst.hpp"
#include "tie/planners/search_tree.hpp"

namespace tie::ompl_adapter {

// A run's solutions as they reach the planner's problem definition. It remembers what it added,
// so that a solution is added only when it improves on the last one.
class SolutionReport {
 public:
  // `planner`: the run's planner (its name, space information and problem definition).
  SolutionReport(const ompl::base::Planner& planner, SpaceConversion spaces);

  // The problem definition's intermediate-solution callback (if any) for a new best plan.
  void improved(const PlanResult& best) const;
  // The end of a solve() call: the best plan (exact when the user's goal accepts its end), or,
  // without one, the path to the tree vertex nearest the goal (approximate, as OMPL's SST).
  // `step`: the planner's propagation step.
  ompl::base::PlannerStatus report(const PlanResult& best, const SearchTree& tree,
                                   const Problem& problem, double step);

 private:
  void addSolution(const PlanResult& plan, bool approximate, double difference) const;

  const ompl::base::Planner* planner_;
  SpaceConversion spaces_;
  double reported_cost_ = kNoSolution;        // best exact-or-not solution added to the pdef
  double reported_difference_ = kNoSolution;  // best approximate one (no solution yet)
};

// The tree's vertices (time coordinate = cost-to-come; the start vertex, vertices in `goal`, the
// others) and edges (with PlannerDataEdgeControl when `data` has controls) added to `data`. The
// states and controls it points to are appended to `states` and `controls`, which must outlive
// `data`.
void addTree(const SearchTree& tree, double step, const ompl::base::Goal* goal,
             const SpaceConversion& spaces, ompl::base::PlannerData& data,
             std::vector<StatePtr>& states, std::vector<ControlPtr>& controls);

}  // namespace tie::ompl_adapter
