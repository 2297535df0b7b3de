#include "reach_screen.hpp"

#include <cmath>

namespace tie::steering {

ReachScreen::ReachScreen(const ZeroOrderHold& zoh, const ControlSet& controls, int hold)
    : Phi_(zoh.Phi),
      g_middle_(zoh.g + zoh.Gu * controls.middle()),
      ellipsoid_(controls.kind == ControlSet::Kind::ellipsoid),
      hold_(hold) {
  if (ellipsoid_) {
    shape_ = controls.shape;
  } else {
    half_widths_ = controls.halfWidths();
  }
  const Eigen::Index n = Phi_.rows();
  Eigen::MatrixXd power = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd H0 = Eigen::MatrixXd::Zero(n, zoh.Gu.cols());
  for (int j = 0; j < hold; ++j) {
    H0 += power * zoh.Gu;
    power = Phi_ * power;
  }
  Phi_hold_ = power;
  H_.push_back(H0);
}

void ReachScreen::start(const Eigen::VectorXd& x0) {
  x_bar_ = x0;
  pieces_ = 0;
}

void ReachScreen::advance() {
  for (int j = 0; j < hold_; ++j) x_bar_ = Phi_ * x_bar_ + g_middle_;
  ++pieces_;
  while (static_cast<int>(H_.size()) < pieces_) H_.push_back(Phi_hold_ * H_.back());
}

double ReachScreen::supportOfPieces(const Eigen::VectorXd& v) const {
  double sum = 0.0;
  for (int p = 0; p < pieces_; ++p) {
    const Eigen::VectorXd w = H_[p].transpose() * v;
    sum +=
        ellipsoid_ ? std::sqrt(std::max(0.0, w.dot(shape_ * w))) : half_widths_.dot(w.cwiseAbs());
  }
  return sum;
}

bool ReachScreen::mayReach(const Eigen::VectorXd& center, const std::vector<int>& indices,
                           double radius) const {
  Eigen::VectorXd v = Eigen::VectorXd::Zero(x_bar_.size());
  for (const int i : indices) v[i] = center[i] - x_bar_[i];
  const double length = v.norm();
  if (!(length > 0.0) || !std::isfinite(length)) return true;
  v /= length;
  const double near = v.dot(x_bar_), spread = supportOfPieces(v), far = v.dot(center);
  // The farthest reachable point along v against the nearest point of the ball along v, with
  // room for the round-off of both sides.
  const double slack = 1e-9 * (1.0 + std::abs(near) + spread + std::abs(far) + radius);
  const bool short_of_ball = near + spread < far - radius - slack;
  return !(short_of_ball && std::isfinite(near + spread + slack));
}

}  // namespace tie::steering
