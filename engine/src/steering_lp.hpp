#pragma once
// The linear program of ZohSteering (docs/steering.md, "The LP"), kept as ONE CLP model whose
// structure never changes between solves except when it has to hold more steps: the start, the
// step count N, the target and inner / outer are all bounds, so each solve is CLP's dual simplex
// from the last basis with its work areas and factorisation kept.
//
// Time runs backwards in the model: y_0 = x_N is the end, and step i reads
//   y_i - Phi y_{i+1} - G v_p = g'        (p = floor(i / h), the control piece of the step)
// for i = 0 .. K - 1, K the capacity. For N steps y_N is fixed to x0, y_0 .. y_{N-1} lie in the
// state bounds and y_{N+1} .. y_K are free (Phi = e^{A dt} is invertible, so the steps past the
// start constrain nothing). The target sits on y_0 and never moves.
//
// Columns: d = y_0 - c (fixed to 0 outside the target's coordinates) and the norm tree over d
// (norm_cone.hpp) whose root t is the only cost: the LP finds the end nearest the target's
// centre, and the target is the bound on t. Per step the piece's controls (a box U: u itself,
// exact; an ellipsoid u = middle + T z, T = V Lambda^(1/2) from shape = V Lambda V^T, with
// |z_j| <= 1 and a norm tree over z bounded like t) and y_{i+1}.
#include <Eigen/Dense>
#include <memory>
#include <vector>

#include "norm_cone.hpp"
#include "tie/engine/linear_system.hpp"
#include "tie/engine/problem.hpp"
#include "tie/engine/zero_order_hold.hpp"

namespace tie::steering {

// The polytopes of one solve.
struct LpSets {
  double state_widen = 0.0;  // every state bound moved outwards by this x max(1, |bound|)
  double target = 0.0;       // the bound on the target tree's root
  double control = 1.0;      // ellipsoid: the bound on each piece's tree root
};

enum class LpOutcome { feasible, infeasible, unknown };

class SteeringLp {
 public:
  SteeringLp(const ZeroOrderHold& zoh, const ControlSet& controls, const Box& bounds, int hold);
  ~SteeringLp();
  SteeringLp(SteeringLp&&) noexcept;
  SteeringLp& operator=(SteeringLp&&) noexcept;

  // (norm <= factor x root bound): the target's, each control piece's.
  double targetFactor() const { return target_tree_.factor; }
  double controlFactor() const { return control_factor_; }
  // x0 and the target: `center` has n entries (unused where `active` is false).
  void setStart(const Eigen::VectorXd& x0);
  void setTarget(const Eigen::VectorXd& center, const std::vector<bool>& active);
  // N steps, a multiple of the hold (the capacity grows to it).
  void setSteps(int steps);
  // Gives back the steps past `steps` when the capacity is far larger (after a long search).
  void trim(int steps);
  // The last solution's objective: the target tree's root, about |P x_N - c|.
  double objective() const;
  void setSets(const LpSets& sets);
  LpOutcome solve();
  // The last solution's control per forward piece (N / h of them), in U's coordinates and not
  // yet clamped into U.
  std::vector<Eigen::VectorXd> pieceControls() const;
  long solves() const { return solves_; }

 private:
  void appendSteps(int to);
  void applyStateBounds();
  void dropWork();
  // New bounds for column c and a nonbasic status they allow; lists the columns that stop or
  // start being fixed when asked to.
  void setColumn(int c, double lower, double upper, std::vector<int>* unfixed = nullptr,
                 std::vector<int>* fixed = nullptr);

  int n_ = 0, m_ = 0, hold_ = 1;
  bool ellipsoid_ = false;
  Eigen::MatrixXd Phi_;
  Eigen::MatrixXd G_;  // Gu (box) or Gu T (ellipsoid)
  Eigen::VectorXd g_;  // g (box) or g + Gu middle (ellipsoid)
  Eigen::MatrixXd T_;  // ellipsoid only
  Eigen::VectorXd u_middle_;
  Box bounds_;
  Eigen::VectorXd lower_scale_, upper_scale_;
  Eigen::VectorXd control_lower_, control_upper_;  // box only
  Eigen::VectorXd x0_;
  LpSets sets_;
  std::vector<bool> active_;
  int steps_ = 0, capacity_ = 0;
  std::vector<int> step_row_, step_col_;  // first row / column of step i's block
  std::vector<int> y_col_;                // first column of y_i
  std::vector<int> piece_col_;            // first column of piece p's controls
  std::vector<int> piece_root_;           // ellipsoid: the root of piece p's tree
  NormTree target_tree_;
  double control_factor_ = 1.0;
  std::unique_ptr<ClpSimplex> model_;
  bool rebuilt_ = true;  // the structure changed since the last solve
  long solves_ = 0;
};

}  // namespace tie::steering
