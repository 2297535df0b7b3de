#pragma once
// The cheap relaxation ZohSteering tests before each LP (docs/steering.md, "The screen"): drop
// the state bounds and keep the exact U and the exact target ball. The N-step reachable set is
// then x_bar_N + sum_p H_p (U - middle), x_bar_N the motion under the middle control and
// H_p = Phi^(p h) sum_{j < h} Phi^j Gu the effect of the p-th piece counted back from the end, so
// its support function in a direction v is exact and costs O(N m n / h):
//   h_N(v) = v^T x_bar_N + sum_p h_U(H_p^T v),
//   h_U(w) = sum_j a_j |w_j| (a box with half-widths a), sqrt(w^T S w) (an ellipsoid of shape S).
// The direction is the one from x_bar_N to the target's centre in the target's coordinates; if
// even the farthest reachable point in it falls short of the ball, no N-step sequence reaches
// the target, with or without state bounds. Never wrong the other way: a non-finite value passes.
#include <Eigen/Dense>
#include <vector>

#include "tie/engine/linear_system.hpp"
#include "tie/engine/zero_order_hold.hpp"

namespace tie::steering {

class ReachScreen {
 public:
  ReachScreen(const ZeroOrderHold& zoh, const ControlSet& controls, int hold);

  // A new search from x0 at N = 0.
  void start(const Eigen::VectorXd& x0);
  // N += hold.
  void advance();
  // False only if no sequence of the current N steps (state bounds ignored) ends in the ball
  // |P x - center| <= radius; `center` has n entries, `indices` the target coordinates.
  bool mayReach(const Eigen::VectorXd& center, const std::vector<int>& indices,
                double radius) const;

 private:
  double supportOfPieces(const Eigen::VectorXd& v) const;

  Eigen::MatrixXd Phi_;
  Eigen::VectorXd g_middle_;  // g + Gu middle
  Eigen::MatrixXd Phi_hold_;  // Phi^h
  bool ellipsoid_ = false;
  Eigen::VectorXd half_widths_;
  Eigen::MatrixXd shape_;
  int hold_ = 1;
  std::vector<Eigen::MatrixXd> H_;  // H_p, grown as the searches need them
  Eigen::VectorXd x_bar_;
  int pieces_ = 0;
};

}  // namespace tie::steering
