// n / 2 double integrators (chain_problem.hpp).
#include "tie/bench/chain_problem.hpp"

#include <stdexcept>
#include <string>

namespace tie::bench {

Problem chainOfIntegrators(int n) {
  if (n < 2 || n > kMaxDimension || n % 2 != 0) {
    throw std::invalid_argument("chainOfIntegrators: dimension " + std::to_string(n) +
                                " (expected an even number in [2, " +
                                std::to_string(kMaxDimension) + "])");
  }
  const int m = n / 2;
  Problem p;
  p.name = "chain" + std::to_string(n);
  p.description = std::to_string(m) + " double integrators";
  p.system.A = Eigen::MatrixXd::Zero(n, n);
  p.system.B = Eigen::MatrixXd::Zero(n, m);
  p.system.c = Eigen::VectorXd::Zero(n);
  p.state_bounds.lower = Eigen::VectorXd(n);
  p.state_bounds.upper = Eigen::VectorXd(n);
  for (int i = 0; i < m; ++i) {
    p.system.A(2 * i, 2 * i + 1) = 1.0;  // position' = velocity
    p.system.B(2 * i + 1, i) = 1.0;      // velocity' = u_i
    p.state_bounds.lower.segment(2 * i, 2) << -5.0, -3.0;
    p.state_bounds.upper.segment(2 * i, 2) << 5.0, 3.0;
  }
  p.system.controls =
      ControlSet::makeBox(Eigen::VectorXd::Constant(m, -1.0), Eigen::VectorXd::Constant(m, 1.0));
  p.start = Eigen::VectorXd::Zero(n);
  p.start[0] = -2.0;
  p.goal.center = Eigen::VectorXd::Zero(n);
  p.goal.center[0] = 2.0;
  p.goal.radius = 1.0;
  return p;
}

ReachOptions chainReachOptions() {
  ReachOptions o;
  o.horizon = 10.0;
  return o;
}

}  // namespace tie::bench
