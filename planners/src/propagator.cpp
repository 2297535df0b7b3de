#include "tie/planners/propagator.hpp"

#include "tie/engine/ball_sampler.hpp"

namespace tie {

LinearPropagator::LinearPropagator(const LinearSystem& system, double step)
    : zoh_(system, step), controls_(system.controls) {
  if (controls_.kind == ControlSet::Kind::ellipsoid) {
    control_chol_ = Eigen::LLT<Eigen::MatrixXd>(controls_.shape).matrixL();
  }
}

void LinearPropagator::sampleControl(RandomStream& rng, Eigen::Ref<Eigen::VectorXd> u) const {
  if (controls_.kind == ControlSet::Kind::box) {
    for (Eigen::Index i = 0; i < u.size(); ++i)
      u[i] = rng.uniform(controls_.lower[i], controls_.upper[i]);
  } else {
    sampleUnitBall(rng, u);
    u = controls_.center + control_chol_ * u;
  }
}

}  // namespace tie
