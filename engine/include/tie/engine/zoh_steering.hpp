#pragma once
// Exact steering of x' = A x + B u + c under zero-order-hold controls at a fixed step dt, and a
// lower bound on the minimum time (docs/steering.md).
//
// With x_{k+1} = Phi x_k + Gu u_k + g (ZeroOrderHold) every state is affine in the controls, so
// "some N-step sequence with u_k in U, every x_k (k = 1 .. N) in the closed state bounds and x_N
// in the target" is a linear program once U and the target are polytopes. The search takes
// N = 0, h, 2h, ... (h the hold length: each control is held for h steps) up to max_steps, one
// LP per N, warm-started from the previous one.
//
// What is sound, and why:
//  * lower (minimumTime): the LP with OUTER polytopes is a relaxation of the true problem, so any
//    N whose relaxation is infeasible has no sequence either. The target ball and an
//    ellipsoidal U are Ben-Tal-Nemirovski polytopes that contain them (within a factor
//    1 + 2e-5 per tree level for the target, 1 + 3e-4 for U), widened by 1e-7 relative, and the
//    state bounds are widened by 1e-7 relative. Feasibility in N is not monotone (state
//    bounds), so every N from 0 up is tested; the smallest N that passes is a lower bound on
//    the steps of ANY ZOH sequence at this dt and hold. Before each LP a cheaper relaxation (no
//    state bounds, the exact ball and U, one separating direction: the support function of the
//    reachable set) may skip N; an LP that ends without a verdict counts as feasible. What
//    this rests on is CLP's "infeasible" at primal tolerance 1e-9 on sets widened by 1e-7; for
//    an ellipsoidal U, where CLP's dual simplex was seen to call feasible LPs infeasible, the
//    verdict is confirmed by its primal simplex.
//  * upper (steer and minimumTime): a sequence is only returned after it was re-simulated with
//    ZeroOrderHold::apply from x0 (not the LP's values) and every state was found inside the
//    closed state bounds, the end inside the exact target, every control inside U exactly. The
//    candidates come from the outer LP's own solution (often already inside the exact sets:
//    then lower and upper are the same N) and from INNER LPs: the same polytopes with their
//    bounds divided by the approximation factor (so they lie inside the ball and U) and
//    shrunk, as are the state bounds, by a margin that grows (1e-7, 1e-6, 1e-5 relative) when
//    round-off puts a re-simulated state a hair outside.
//  * Which of several equally near LP solutions comes back depends on the basis left by earlier
//    calls, so a verdict that hinges on such a tie (a point target, an outer solution whose
//    controls had to be pulled into an ellipsoidal U) can differ between calls; every returned
//    sequence is verified either way.
//
// One object keeps one CLP model and its basis between calls (a new x0 or target changes bounds
// only), so it is used from ONE thread at a time: keep one per thread, or call it from serial
// code. Bad input is an InputError naming the field.
#include <Eigen/Dense>
#include <functional>
#include <memory>
#include <vector>

#include "tie/engine/linear_system.hpp"
#include "tie/engine/problem.hpp"
#include "tie/engine/zero_order_hold.hpp"

namespace tie {

// The ball |P x - center| <= radius, P picking the coordinates `indices` (all n when empty); the
// other coordinates are free within the state bounds. center has one entry per picked
// coordinate. A state with a tolerance, a ball and the problem's goal set are all such targets;
// so is a goal on some coordinates (a position within 0.05, any velocity).
struct SteerTarget {
  Eigen::VectorXd center;
  double radius = 0.0;
  std::vector<int> indices;  // strictly increasing state coordinates; empty = all

  static SteerTarget ball(Eigen::VectorXd center, double radius) {
    return {std::move(center), radius, {}};
  }
  static SteerTarget goal(const GoalRegion& goal) {
    return {goal.center, goal.radius, goal.indices};
  }
  // Exact membership (the test a steer result passes).
  bool contains(const Eigen::VectorXd& x) const;
};

struct SteerResult {
  bool found = false;
  int steps = 0;                          // N (a multiple of the hold length)
  std::vector<Eigen::VectorXd> controls;  // N, one per step (a held control repeats), each in U
  std::vector<Eigen::VectorXd> states;    // N + 1, re-simulated with ZeroOrderHold::apply
};

struct MinimumTime {
  // dt x the smallest N whose outer LP is feasible; when no N <= max_steps is, dt x the next
  // multiple of the hold above max_steps (the time is longer than max_steps steps).
  double lower = 0.0;
  // dt x the N of the first verified steer; +infinity if none within max_steps.
  double upper = 0.0;
  int steps_lower = -1;  // -1: no N <= max_steps passed the outer LP
  int steps_upper = -1;  // -1: no verified sequence within max_steps
  // The outer LP's own solution at steps_lower re-simulated into the exact target: lower and
  // upper are the same N, the minimum is known exactly.
  bool exact = false;
};

class ZohSteering {
 public:
  // InputError for a non-positive or non-finite dt, bounds of the wrong size or with
  // lower > upper, a hold below 1 or an invalid control set.
  ZohSteering(const LinearSystem& system, double dt, const Box& state_bounds, int hold = 1);
  ~ZohSteering();
  ZohSteering(ZohSteering&&) noexcept;
  ZohSteering& operator=(ZohSteering&&) noexcept;
  ZohSteering(const ZohSteering&) = delete;
  ZohSteering& operator=(const ZohSteering&) = delete;

  int stateDimension() const;
  double dt() const;
  int hold() const;
  const ZeroOrderHold& zeroOrderHold() const;

  // The first verified sequence of N <= max_steps steps from x0 into the target (see above), or
  // found = false. InputError for an x0 or target of the wrong size, a negative or non-finite
  // radius, bad indices, or max_steps outside 0 .. kMaxSteerSteps (or too large an LP, see
  // kMaxSteerEntries).
  SteerResult steer(const Eigen::VectorXd& x0, const SteerTarget& target, int max_steps);
  // Both bounds of the search above (same inputs and errors as steer).
  MinimumTime minimumTime(const Eigen::VectorXd& x0, const SteerTarget& target, int max_steps);

  // LPs solved since construction (for benchmarks and tests of the warm starts).
  long lpSolves() const;
  // A predicate checked before every step count of a search (steer, minimumTime): when it holds,
  // the search ends as if nothing were found. For a caller whose budget runs out mid-search (a
  // planner's time limit or stop); none by default.
  void setInterrupt(std::function<bool()> interrupt);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tie
