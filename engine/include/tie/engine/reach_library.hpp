#pragma once
// The library of reachable sets on the grid t_k = k delta, k = 0 .. K (K delta = horizon):
//   forward(k)  ⊇ X_f(t_k)   states reachable from the start at exactly t_k,
//   backward(k) ⊇ X_b(t_k)   states that reach the (inflated) goal at exactly t_k.
// Built by the sound discrete ellipsoid recursion of docs/reachability.md (one segment per box
// input, a ball for the within-step remainder, trace weights plus direction-tight families,
// intersected), or by the paper's hypersphere bound for comparison.
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "tie/engine/linear_system.hpp"
#include "tie/engine/plan_config.hpp"
#include "tie/engine/problem.hpp"
#include "tie/engine/reach_set.hpp"

namespace tie {

enum class ReachMethod { ellipsoid, sphere };

std::string toString(ReachMethod method);
// "ellipsoid" or "sphere"; InputError "<name>: unknown method 'x' (expected ellipsoid or sphere)"
// otherwise, `name` being how the caller's input calls it ("--method", "method").
ReachMethod parseReachMethod(const std::string& text, const std::string& name);

struct ReachOptions {
  ReachMethod method = ReachMethod::ellipsoid;
  double delta = 0.1;
  double horizon = 30.0;
  int directions = kDefaultDirections;  // extra direction-tight ellipsoids per grid point
  int substeps = 10;                    // recursion steps per grid interval
  bool inflate_goal = true;             // false: the paper's literal goal (unsound tau grid)
  double start_radius = 1e-6;           // the start as a tiny ball (paper section VI)
  double weight_floor = 1e-3;           // direction weights floored at this * trace weight

  // Throws InputError through `r` naming the first option out of range for an n-dimensional
  // system, or the limit of limits.hpp the library would exceed.
  void validate(int n, const input::Reporter& r) const;
  // The grid and directions of a configuration's `tie` part (a problem file's `tie:` section),
  // the other options at their defaults.
  static ReachOptions fromParams(const TieParams& params);
};

// Gronwall radius of section 5: any admissible motion of duration <= delta from a point of the
// goal set (here its outer ellipsoid, outerGoalEllipsoid) stays within this distance of that
// point.
double goalInflation(const LinearSystem& system, const AxisEllipsoid& goal, double delta);

class ReachLibrary {
 public:
  // The backward sets start from the goal set ∩ the state bounds (outerGoalEllipsoid), inflated.
  static ReachLibrary build(const Problem& problem, const ReachOptions& options);
  // For a goal ball on every coordinate, which needs no state bounds; InputError for a goal on
  // some coordinates (goal.indices: build from the Problem).
  static ReachLibrary build(const LinearSystem& system, const Eigen::VectorXd& start,
                            const GoalRegion& goal, const ReachOptions& options);

  int dimension() const { return dimension_; }
  double delta() const { return options_.delta; }
  const ReachOptions& options() const { return options_; }
  // Number of the last grid point K; forward(k) and backward(k) exist for k = 0 .. K.
  int lastIndex() const { return static_cast<int>(forward_.size()) - 1; }
  double horizon() const { return lastIndex() * options_.delta; }
  double goalInflation() const { return goal_inflation_; }
  // Where backward(0) starts: the goal set's outer ellipsoid, every axis grown by the inflation
  // (an axis-aligned ellipsoid with axes a_i plus a ball of radius rho lies inside the one with
  // axes a_i + rho: the support functions add, and sqrt(sum (a_i + rho)^2 d_i^2) is at least
  // sqrt(sum a_i^2 d_i^2) + rho |d| by the triangle inequality).
  const AxisEllipsoid& inflatedGoal() const { return inflated_goal_; }
  const ReachSet& forward(int k) const { return forward_[k]; }
  const ReachSet& backward(int k) const { return backward_[k]; }
  // Nearest grid index to time t, clamped to [0, K].
  int nearestIndex(double t) const;
  // The library's lower bound on the cost from `start` to the goal: delta * min{k : start in
  // backward(k)} (the smallest T for which Alg. 2 keeps `start` itself, as a vertex of
  // cost-to-come 0); -1 if no backward set contains it. Throws std::invalid_argument unless start
  // has dimension() entries.
  double lowerBound(const Eigen::Ref<const Eigen::VectorXd>& start) const;

 private:
  int dimension_ = 0;
  ReachOptions options_;
  static ReachLibrary build(const LinearSystem& system, const Eigen::VectorXd& start,
                            const GoalRegion& goal, const AxisEllipsoid& goal_set,
                            const ReachOptions& options);

  double goal_inflation_ = 0.0;
  AxisEllipsoid inflated_goal_;
  std::vector<ReachSet> forward_;
  std::vector<ReachSet> backward_;
};

}  // namespace tie
