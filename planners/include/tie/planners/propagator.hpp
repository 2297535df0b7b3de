#pragma once
// Exact propagation of the linear system with zero-order hold: Phi, Gu, g for the planner's step
// are precomputed once from one matrix exponential, so a step is x <- Phi x + Gu u + g.
// Controls are drawn uniformly from the control set.
#include <Eigen/Dense>

#include "tie/engine/linear_system.hpp"
#include "tie/engine/random_stream.hpp"
#include "tie/engine/zero_order_hold.hpp"

namespace tie {

class LinearPropagator {
 public:
  LinearPropagator(const LinearSystem& system, double step);

  double step() const { return zoh_.dt; }
  int stateDimension() const { return static_cast<int>(zoh_.Phi.rows()); }
  int controlDimension() const { return static_cast<int>(zoh_.Gu.cols()); }
  // One step: next = Phi x + Gu u + g (next must not alias x).
  void step(const Eigen::Ref<const Eigen::VectorXd>& x, const Eigen::Ref<const Eigen::VectorXd>& u,
            Eigen::Ref<Eigen::VectorXd> next) const {
    next.noalias() = zoh_.Phi * x;
    next.noalias() += zoh_.Gu * u;
    next += zoh_.g;
  }
  // A control drawn uniformly from U.
  void sampleControl(RandomStream& rng, Eigen::Ref<Eigen::VectorXd> u) const;

 private:
  ZeroOrderHold zoh_;
  ControlSet controls_;
  Eigen::MatrixXd control_chol_;  // for an ellipsoidal U
};

}  // namespace tie
