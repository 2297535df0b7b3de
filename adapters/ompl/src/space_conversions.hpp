#pragma once
// Between OMPL's spaces and tie, for TimeInformedSST (an implementation detail of the adapter, not
// installed): tie's model states and controls in the RealVector states and controls of an OMPL
// control space (a state space of dimension n + 1 carries elapsed time in its last coordinate),
// the tie Problem read from a control::SpaceInformation, a linear model and a problem definition's
// start and goal, and the user's OMPL validity checker as tie's.
#include <ompl/base/PlannerStatus.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/control/SpaceInformation.h>
#include <tbb/enumerable_thread_specific.h>

#include <Eigen/Dense>

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "tie/engine/plan_config.hpp"
#include "tie/engine/problem.hpp"
#include "tie/planners/state_validity_checker.hpp"

namespace tie::ompl_adapter {

// The adapter's errors: ompl::Exception("<planner>: <what>").
[[noreturn]] void throwPlannerError(const std::string& planner_name, const std::string& what);

struct StateDeleter {
  const ompl::base::SpaceInformation* si;
  void operator()(ompl::base::State* s) const { si->freeState(s); }
};
using StatePtr = std::unique_ptr<ompl::base::State, StateDeleter>;

struct ControlDeleter {
  const ompl::control::SpaceInformation* si;
  void operator()(ompl::control::Control* c) const { si->freeControl(c); }
};
using ControlPtr = std::unique_ptr<ompl::control::Control, ControlDeleter>;

// tie's n model coordinates in the states and controls of an OMPL control space.
class SpaceConversion {
 public:
  SpaceConversion(const ompl::control::SpaceInformation& si, int n);

  StatePtr allocState() const;
  ControlPtr allocControl() const;
  // x into the first coordinates, t into the time coordinate (if the space has one).
  void writeState(const Eigen::Ref<const Eigen::VectorXd>& x, double t, ompl::base::State* s) const;
  Eigen::VectorXd readState(const ompl::base::State* s) const;
  void writeControl(const Eigen::Ref<const Eigen::VectorXd>& u, ompl::control::Control* c) const;

 private:
  const ompl::control::SpaceInformation* si_;
  int n_;
  bool time_coordinate_;
};

// x' = A x + B u + c.
struct LinearModel {
  Eigen::MatrixXd A, B;
  Eigen::VectorXd c;
};

// What TimeInformedSST is configured with that ends up in the tie problem.
struct ProblemConfig {
  std::optional<LinearModel> model;
  std::optional<Eigen::VectorXd> goal_center;
  std::vector<int> goal_indices;  // a goal on these model coordinates only (setGoalIndices)
  PlanConfig plan;                // the planner's step and durations come from the SpaceInformation
};

// The parts of the tie problem that come from the spaces and the configuration; throws
// ompl::Exception (throwPlannerError) when they do not fit together.
Problem problemFromSpaces(const ompl::control::SpaceInformation& si, const ProblemConfig& config,
                          const std::string& planner_name);
// config.plan with the propagation step and control durations of the SpaceInformation (OMPL's to
// set); ompl::Exception when they are out of range.
PlanConfig planConfigFromSpaces(const ompl::control::SpaceInformation& si,
                                const ProblemConfig& config, const std::string& planner_name);

// Start and goal from the problem definition into `p` (a problemFromSpaces problem); a status
// other than UNKNOWN is a failure. `log`: report failures (solve() does; setup()'s early attempt
// stays quiet).
ompl::base::PlannerStatus addQuery(const ompl::base::ProblemDefinitionPtr& pdef,
                                   const ompl::control::SpaceInformation& si,
                                   const ProblemConfig& config, const std::string& planner_name,
                                   bool log, Problem& p);

// The user's ompl::base::StateValidityChecker as the planner's tie::StateValidityChecker. Each
// thread writes the model coordinates into its own OMPL state (a time coordinate stays 0). OMPL
// checkers are not required to be thread-safe (FCL-based ones often share collision objects), so
// calls are serialised unless the user says otherwise.
class OmplValidity final : public StateValidityChecker {
 public:
  OmplValidity(ompl::base::SpaceInformationPtr si, int n, bool thread_safe);

  bool isValid(const Eigen::Ref<const Eigen::VectorXd>& x) const override;

 private:
  ompl::base::SpaceInformationPtr si_;
  int n_;
  bool thread_safe_;
  mutable tbb::enumerable_thread_specific<ompl::base::ScopedState<>> scratch_;
  mutable std::mutex mutex_;
};

}  // namespace tie::ompl_adapter
