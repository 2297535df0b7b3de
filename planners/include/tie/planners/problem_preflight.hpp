#pragma once
// A problem checked against its own obstacles before anything is built or planned, in one place
// that every entry point calls (PlanSetup::setup(), so `tie plan`, Python's tie.plan, the OMPL
// planner and the benchmarks; and `tie study` for every problem before its first trial and in
// every OMPL trial). The problem-file checks see the state boxes only; the validity checker also
// sees the workspace (FCL), so without this a start inside a workspace box is found by the
// planner's first step, and a goal inside obstacles never: the run plans for its whole budget and
// ends unsolved.
//
//   * the start must be valid: InputError "toy2d: start [0, 1.5] lies in
//     obstacles.state_boxes[0]" (or obstacles.workspace.boxes[k], outside state_bounds, or "is
//     refused by the validity checker" for a checker of the caller's that the problem's own
//     obstacles do not explain);
//   * the goal ball must have a valid point among a fixed set (goalTestPoints: its centre, points
//     on its axes at half and nearly full radius, and kGoalSamplePoints points spread over it);
//     only when none is valid is the problem refused. The set is a test, not a proof: a goal
//     whose free part misses every tested point is refused too, which takes a goal more than
//     99% covered by obstacles;
//   * a warning, not a refusal, when a run that builds the reachability library has a goal so
//     inflated (goalInflation, the Gronwall radius of one grid step) that the inflated goal ball
//     contains the state bounds: every state then passes Alg. 2 at every cost, so the
//     time-informed set covers the bounds and prunes nothing (a stiff A = diag(-100, -0.01) with
//     delta 0.1 inflates a 0.5 goal to 2.3e5).
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "tie/engine/problem.hpp"
#include "tie/engine/reach_library.hpp"
#include "tie/planners/state_validity_checker.hpp"

namespace tie {

// Points spread over the goal ball by a fixed sequence, besides its centre and axis points.
inline constexpr int kGoalSamplePoints = 64;

struct PreflightReport {
  std::vector<std::string> warnings;  // one line each, starting with the problem's name
};

// `library`: the options of the reachability library the run builds (nullopt when it builds
// none, and the inflation cannot matter). Throws InputError naming the problem and the obstacle.
PreflightReport preflightProblem(const Problem& problem, const StateValidityChecker& validity,
                                 const std::optional<ReachOptions>& library);

// preflightProblem, with every warning on stderr as one line "tie: warning: ...", each distinct
// warning once per process: a benchmark, an OMPL planner's solve calls and a study's trials set
// the same problem up many times, and say it once (a study's trial processes are forked after the
// study's own check has printed it).
void checkProblemUpFront(const Problem& problem, const StateValidityChecker& validity,
                         const std::optional<ReachOptions>& library);

// The states of the goal set the goal check tests, the same for the same goal and bounds: the
// ball's points as above; for a goal on some coordinates, its free coordinates at the middle of
// the state bounds for the centre and axis points and spread uniformly over them for the others.
std::vector<Eigen::VectorXd> goalTestPoints(const GoalRegion& goal, const Box& state_bounds);

// What makes x invalid as the problem itself sees it: "outside state_bounds",
// "obstacles.state_boxes[k]", "obstacles.workspace.boxes[k]", "obstacles.workspace3d.boxes[k]";
// empty when none of them does (a caller's checker refuses x for reasons of its own).
std::string obstacleAt(const Problem& problem, const Eigen::VectorXd& x);

}  // namespace tie
