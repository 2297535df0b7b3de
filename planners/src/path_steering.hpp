#pragma once
// Exact steering for BatchSST's goal connection and path refinement (docs/planner.md,
// "Steering"): the LP of tie/engine/zoh_steering.hpp proposes a control sequence; here it is
// re-simulated with the planner's own propagator and checked at every step by the planner's
// validity checker, exactly as an extension is, so a segment returned is one the tree could have
// grown itself.
//
// One object per planner, called from the planner's serial part only and in a fixed order: the
// LP keeps its basis between calls and which of several equally good solutions it returns depends
// on the calls before, so a fixed order of calls keeps the plan independent of the thread count.
// Its work is counted in LP solves, a deterministic unit, so that a budget in them does not depend
// on the machine's speed either.
#include <Eigen/Dense>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "tie/engine/plan_config.hpp"
#include "tie/engine/problem.hpp"
#include "tie/engine/zoh_steering.hpp"
#include "tie/planners/propagator.hpp"
#include "tie/planners/state_validity_checker.hpp"

namespace tie {

// A steered segment: `controls[k]` held for `hold` steps from `states[k]` to `states[k + 1]`
// (the planner's propagator's states, every step of it valid).
struct SteeredSegment {
  int hold = 1;
  std::vector<Eigen::VectorXd> controls;
  std::vector<Eigen::VectorXd> states;  // controls.size() + 1, states[0] the segment's start
  int steps() const { return hold * static_cast<int>(controls.size()); }
};

class PathSteering {
 public:
  // `problem`, `validity` must outlive the object.
  PathSteering(const Problem& problem, const PlannerParams& planner,
               const StateValidityChecker& validity);

  // The steps a control is held (the planner's min_steps: every tree edge has at least as many).
  int hold() const { return hold_; }

  // A valid segment from x into the goal set in at most max_steps steps (the fewest the search
  // finds), or nothing.
  std::optional<SteeredSegment> toGoal(const Eigen::VectorXd& x, int max_steps);
  // A valid segment from x to within `tolerance` of y in at most max_steps steps, or nothing.
  std::optional<SteeredSegment> toState(const Eigen::VectorXd& x, const Eigen::VectorXd& y,
                                        double tolerance, int max_steps);
  // Whether `controls`, each held `hold` steps from x, stay valid at every step; the states at
  // the ends of the controls into `states` (x first).
  bool resimulate(const Eigen::VectorXd& x, const std::vector<Eigen::VectorXd>& controls,
                  std::vector<Eigen::VectorXd>& states) const;

  std::uint64_t attempts() const { return attempts_; }
  std::uint64_t found() const { return found_; }
  // Attempts whose LP found controls that then left the valid states (an obstacle in the way).
  std::uint64_t blocked() const { return blocked_; }
  std::uint64_t lpSolves() const { return std::uint64_t(steering_.lpSolves()); }
  // Ends a search between its LPs when it holds (ZohSteering::setInterrupt).
  void setInterrupt(std::function<bool()> interrupt) {
    steering_.setInterrupt(std::move(interrupt));
  }

 private:
  std::optional<SteeredSegment> validated(const Eigen::VectorXd& x, const SteerResult& r);

  const Problem* problem_;
  const StateValidityChecker* validity_;
  LinearPropagator propagator_;
  int hold_;
  ZohSteering steering_;
  std::uint64_t attempts_ = 0, found_ = 0, blocked_ = 0;
};

}  // namespace tie
