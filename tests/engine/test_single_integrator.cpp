// The single integrator x' = u, ||u|| <= u_max (paper section V): the forward set is the ball of
// radius u_max t, and the time-informed set is the prolate hyperspheroid
// ||x - x_s|| + ||x - x_g|| <= u_max T.
#include <gtest/gtest.h>

#include "tie/engine/ball_sampler.hpp"
#include "tie/engine/reach_library.hpp"
#include "tie/engine/vertex_inclusion.hpp"

namespace tie {
namespace {

Problem singleIntegrator(int n, double umax) {
  Problem p;
  p.name = "single_integrator";
  p.system.A = Eigen::MatrixXd::Zero(n, n);
  p.system.B = Eigen::MatrixXd::Identity(n, n);
  p.system.c = Eigen::VectorXd::Zero(n);
  p.system.controls = ControlSet::makeEllipsoid(Eigen::VectorXd::Zero(n),
                                                umax * umax * Eigen::MatrixXd::Identity(n, n));
  p.start = Eigen::VectorXd::Zero(n);
  p.goal.center = Eigen::VectorXd::Zero(n);
  p.goal.center[0] = 3.0;
  p.goal.radius = 0.05;
  p.state_bounds.lower = Eigen::VectorXd::Constant(n, -10);
  p.state_bounds.upper = Eigen::VectorXd::Constant(n, 10);
  return p;
}

ReachOptions tenSeconds() {
  ReachOptions o;
  o.horizon = 10.0;
  return o;
}

class SingleIntegrator : public ::testing::TestWithParam<int> {};

TEST_P(SingleIntegrator, ForwardSetIsTheBallOfRadiusUmaxT) {
  const int n = GetParam();
  const double umax = 0.8;
  const Problem p = singleIntegrator(n, umax);
  const ReachLibrary lib = ReachLibrary::build(p, tenSeconds());
  double worst = 0.0;
  for (int k = 1; k <= lib.lastIndex(); ++k) {
    const double t = k * lib.delta();
    for (const auto& member : lib.forward(k).members()) {
      const Eigen::VectorXd ev =
          Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(member.shape()).eigenvalues();
      for (Eigen::Index i = 0; i < ev.size(); ++i) {
        worst = std::max(worst, std::abs(std::sqrt(ev[i]) / (umax * t) - 1.0));
      }
      EXPECT_LT((member.center() - p.start).norm(), 1e-12);
    }
  }
  EXPECT_LE(worst, 0.01) << "largest relative radius error";
  RecordProperty("largest_radius_error", std::to_string(worst));
}

TEST_P(SingleIntegrator, TimeInformedSetIsTheProlateSpheroid) {
  const int n = GetParam();
  const double umax = 1.0, T = 5.0;
  const Problem p = singleIntegrator(n, umax);
  const ReachLibrary lib = ReachLibrary::build(p, tenSeconds());
  const VertexInclusion inclusion(lib);
  // The grid TIS lies between the spheroid and the spheroid grown by 2 delta + r + rho_delta
  // (one grid step each way and the inflated goal), so classify only points away from that band.
  const double margin = 2 * lib.delta() + lib.inflatedGoal().axes.maxCoeff() + 1e-6;
  RandomStream rng(3, n);
  int inside = 0, outside = 0;
  for (int i = 0; i < 4000; ++i) {
    Eigen::VectorXd x(n);
    // The spheroid's box: x_0 in [-1, 4], |x_j| <= 2 (semi-axes 2.5 and 2), with a rim.
    x[0] = rng.uniform(-1.5, 4.5);
    for (int j = 1; j < n; ++j) x[j] = rng.uniform(-2.4, 2.4);
    const double f = (x - p.start).norm() + (x - p.goal.center).norm();
    if (f <= umax * T) {
      ++inside;
      EXPECT_TRUE(inclusion.inTimeInformedSet(x, T)) << "f = " << f;
    } else if (f > umax * T + margin) {
      ++outside;
      EXPECT_FALSE(inclusion.inTimeInformedSet(x, T)) << "f = " << f;
    }
  }
  EXPECT_GT(inside, 100);
  EXPECT_GT(outside, 100);
}

INSTANTIATE_TEST_SUITE_P(Dimensions, SingleIntegrator, ::testing::Values(2, 3, 5));

}  // namespace
}  // namespace tie
