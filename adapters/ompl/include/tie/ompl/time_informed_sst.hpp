#pragma once
// tie's batch-aware SST (planners/, docs/planner.md) as an OMPL planner, for a user's own OMPL
// control problem:
//
//   auto planner =
//       std::make_shared<tie::ompl_adapter::TimeInformedSST>(setup.getSpaceInformation());
//   planner->setLinearModel(A, B, c);   // the dynamics the space's propagator integrates
//   planner->setStrategy("tie");        // or "uniform", "ip"
//   setup.setPlanner(planner);
//   setup.solve(5.0);
//
// What it reads from OMPL:
//   * states: a RealVectorStateSpace of dimension n (= rows of A), or n + 1 whose last coordinate
//     is elapsed time (as tie::ompl_adapter::makeSimpleSetup's space). Its bounds (first n
//     coordinates, finite) are the state bounds the strategies sample;
//   * controls: a RealVectorControlSpace of dimension m (= columns of B) whose bounds are the
//     control box U;
//   * propagation: the step size and the min / max control duration (in steps) of the
//     control::SpaceInformation. The planner propagates with the exact zero-order hold of
//     (A, B, c) itself; the space's StatePropagator is not called while planning (it is what
//     PathControl::check() re-propagates with, so it must integrate the same model);
//   * validity: the space's StateValidityChecker, called on the state after every propagation
//     step (an invalid step discards the extension), and on the start. As in OMPL, bounds are the
//     checker's business (e.g. si->satisfiesBounds in it). The checker sees the model coordinates;
//     a time coordinate is 0 (tie's models are time-invariant). With threads > 1 the planner runs
//     extensions in parallel: calls are serialised through a mutex unless
//     setValidityCheckerThreadSafe(true) says the checker may be called concurrently;
//   * goal: an ompl::base::GoalRegion. The planner's goal set is the ball ||x - x_g|| <= threshold
//     on the n model coordinates, or on those setGoalIndices() names (the reachability library's
//     backward sets start from it); x_g is the state of an ompl::base::GoalState, or what
//     setGoalCenter() gave (for other regions). A
//     solution is reported exact when the user's goal->isSatisfied() accepts its end, approximate
//     (with the goal's distance) otherwise;
//   * cost: time (the path's total control duration). If the problem definition has an
//     optimization objective, a best time that satisfies it (isSatisfied(Cost(time))) stops the
//     run, and the solution carries the time as its cost.
//
// What it gives back: the best path as a control::PathControl (one segment per tree edge, states
// at the segment ends) added to the problem definition; the problem definition's
// intermediate-solution callback on every improvement (states from the end back to the start, as
// OMPL's SST); getPlannerData() with PlannerDataEdgeControl edges; progress properties
// "best cost REAL", "fallback ratio REAL" (Alg. 1 fallbacks / Alg. 1 samples) and
// "vertices INTEGER", safe to read from another thread (ompl::tools::Benchmark does); and the
// declared parameters listed below, which appear in Benchmark logs.
//
// Runs: solve() starts a run, or continues the current one; clear() ends it (tree, solution, seed,
// counters). The reachability library is derived data: it is rebuilt only when the model, start,
// goal or library parameters change, so repeated runs (Benchmark) pay for it once, in setup().
// Parameters are read when a run starts; changing them takes effect after clear().
// Seeds: a run with setSeed(s) is reproducible (with setIterationLimit, bit for bit; with a time
// budget up to where it stops); without it every run draws its seed from an ompl::RNG, so that
// ompl::RNG::setSeed makes a whole benchmark reproducible.
#include <ompl/base/Planner.h>
#include <ompl/control/SpaceInformation.h>
#include <Eigen/Dense>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "tie/engine/plan_config.hpp"
#include "tie/engine/problem.hpp"
#include "tie/engine/reach_library.hpp"
#include "tie/planners/batch_sst.hpp"
#include "tie/planners/strategy_registry.hpp"

namespace tie::ompl_adapter {

class TimeInformedSST : public ompl::base::Planner {
 public:
  explicit TimeInformedSST(const ompl::control::SpaceInformationPtr& si);
  TimeInformedSST(const ompl::control::SpaceInformationPtr& si, Eigen::MatrixXd A,
                  Eigen::MatrixXd B, Eigen::VectorXd c);
  ~TimeInformedSST() override;

  // x' = A x + B u + c, A n x n, B n x m, c n (checked against the spaces in setup()).
  void setLinearModel(Eigen::MatrixXd A, Eigen::MatrixXd B, Eigen::VectorXd c);
  // The goal ball's centre (n model coordinates, or one per goal index) for a GoalRegion that is
  // not a GoalState; takes precedence over a GoalState's state.
  void setGoalCenter(Eigen::VectorXd center);
  // A goal on some model coordinates (strictly increasing; empty, the default: all of them): the
  // ball is in those, the others are free within the state bounds (docs/problem-files.md, goal
  // indices). The centre (setGoalCenter) then has one entry per index. The problem definition's
  // GoalRegion should measure the same distance, as its isSatisfied() decides "exact".
  void setGoalIndices(std::vector<int> indices);
  // A fixed seed for every run (see above); clearSeed() returns to drawing one per run.
  void setSeed(std::uint64_t seed);
  void clearSeed();
  // Samples per solve() call on top of the termination condition; 0 (default): no limit.
  void setIterationLimit(std::uint64_t iterations);
  void setValidityCheckerThreadSafe(bool thread_safe);

  // Declared parameters (params(), Benchmark logs): every parameter of a tie PlanConfig by its
  // name (configParameters(): selection_radius, pruning_radius, goal_bias, delta, n_s, horizon,
  // directions; the step and control durations are the SpaceInformation's), checked as a problem
  // file's (ompl::Exception naming the value), the strategy and its options, batch and threads.
  // Defaults: PlannerParams and TieParams.
  void setPlanParameter(const std::string& name, double value);
  double getPlanParameter(const std::string& name) const;
  // The whole configuration at once (its step and durations are ignored: the SpaceInformation's).
  void setPlanConfig(const PlanConfig& config);
  const PlanConfig& getPlanConfig() const;
  void setSelectionRadius(double radius);
  double getSelectionRadius() const;
  void setPruningRadius(double radius);
  double getPruningRadius() const;
  void setGoalBias(double bias);
  double getGoalBias() const;
  void setStrategy(std::string name);  // a name of the strategy registry (its default: tie)
  std::string getStrategy() const;
  // A strategy option of the registry by key ("tau_grid", "tree_recheck"), value as a string;
  // also declared as OMPL parameters of the same names.
  void setStrategyOption(const std::string& key, const std::string& value);
  std::string getStrategyOption(const std::string& key) const;
  void setNs(int n_s);  // Alg. 1 draws per sample
  int getNs() const;
  void setDelta(double delta);  // library grid spacing [s]
  double getDelta() const;
  void setDirections(int directions);  // direction-tight ellipsoids per grid point
  int getDirections() const;
  void setHorizon(double horizon);  // library horizon [s]
  double getHorizon() const;
  void setBatch(int batch);  // samples per round
  int getBatch() const;
  void setThreads(int threads);
  int getThreads() const;

  void setup() override;
  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  void clear() override;
  // Vertices (time coordinate = cost-to-come) and edges of the current tree; the states and
  // controls they point to are owned by the planner until clear() (as OMPL planners' own).
  void getPlannerData(ompl::base::PlannerData& data) const override;

  // The current run: best time (+infinity before a solution), its plan in tie's terms (controls,
  // every step's state) and counters. Empty / zero before a run.
  double bestCost() const;
  PlanResult lastResult() const;
  // The library the "tie" strategy uses (null before setup() / for the other strategies), e.g.
  // to share with a TimeInformedStateSampler.
  std::shared_ptr<const ReachLibrary> library() const;
  // The tie problem the current run plans on (null before a run).
  const Problem* problem() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// A TimeInformedSST for a tie Problem set up with makeSimpleSetup (or any setup of the same
// spaces): the problem's model and goal centre, the configuration `config` (e.g. a problem
// file's), and `strategy` (empty: the registry's default).
std::shared_ptr<TimeInformedSST> makeTimeInformedSST(const ompl::control::SpaceInformationPtr& si,
                                                     const Problem& problem,
                                                     const PlanConfig& config = {},
                                                     const std::string& strategy = "");

}  // namespace tie::ompl_adapter
