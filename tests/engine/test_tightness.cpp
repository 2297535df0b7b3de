// The exact reachable set (support function by quadrature), the 2-D area measurements, and the
// tightness promise of docs/reachability.md: stored sets contain the exact set, and the default
// library is within 10% of its area on toy2d.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "tie/engine/exact_reach.hpp"
#include "tie/engine/input_error.hpp"
#include "tie/engine/problem_file.hpp"
#include "tie/engine/reach_library.hpp"
#include "tie/engine/zero_order_hold.hpp"

namespace {

using tie::ControlSet;
using tie::ExactReachSupport;
using tie::LinearSystem;

constexpr double kPi = std::numbers::pi;

Eigen::VectorXd vec(std::initializer_list<double> values) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double x : values) v[i++] = x;
  return v;
}

Eigen::Vector2d unit(double theta) {
  return {std::cos(theta), std::sin(theta)};
}

LinearSystem singleIntegratorBox() {
  LinearSystem s;
  s.A = Eigen::MatrixXd::Zero(2, 2);
  s.B = Eigen::MatrixXd::Identity(2, 2);
  s.c = Eigen::VectorXd::Zero(2);
  s.controls = ControlSet::makeBox(vec({-1, -1}), vec({1, 1}));
  return s;
}

LinearSystem singleIntegratorDisc(const Eigen::Matrix2d& shape) {
  LinearSystem s = singleIntegratorBox();
  s.controls = ControlSet::makeEllipsoid(vec({0, 0}), shape);
  return s;
}

LinearSystem doubleIntegrator() {
  LinearSystem s;
  s.A = Eigen::MatrixXd(2, 2);
  s.A << 0, 1, 0, 0;
  s.B = Eigen::MatrixXd(2, 1);
  s.B << 0, 1;
  s.c = Eigen::VectorXd::Zero(2);
  s.controls = ControlSet::makeBox(vec({-1}), vec({1}));
  return s;
}

// The paper's 2-D system (docs/problems.md, toy2d), built in code so that this test does not
// depend on the problem file.
tie::Problem toy2d() {
  tie::Problem p;
  p.name = "toy2d";
  p.system.A = Eigen::MatrixXd(2, 2);
  p.system.A << 0.0, 0.5, -0.1, 0.2;
  p.system.B = Eigen::MatrixXd(2, 1);
  p.system.B << 0.0, 1.0;
  p.system.c = Eigen::VectorXd::Zero(2);
  p.system.controls = ControlSet::makeBox(vec({-0.5}), vec({0.5}));
  p.state_bounds = {vec({-5, -3}), vec({5, 3})};
  p.start = vec({-3, 0});
  p.goal = {vec({3, 0}), 0.5, {}};
  return p;
}

// Its library options: delta 0.1, horizon 30 s (the file's tie section).
tie::ReachOptions toy2dOptions() {
  tie::TieParams t;
  t.delta = 0.1;
  t.horizon = 30.0;
  return tie::ReachOptions::fromParams(t);
}

// ---------------------------------------------------------------- (1) closed forms

TEST(ExactReachSupport, SingleIntegratorBoxIsTheSquare) {
  const Eigen::VectorXd start = vec({0.3, -0.2});
  const double t = 1.7;
  const ExactReachSupport h(singleIntegratorBox(), start, t);
  EXPECT_NEAR((h.center() - start).norm(), 0.0, 1e-14);
  for (int j = 0; j < 37; ++j) {
    const Eigen::Vector2d l = 2.5 * unit(0.17 * j);
    EXPECT_NEAR(h(l), l.dot(start) + t * (std::abs(l.x()) + std::abs(l.y())), 1e-12) << j;
  }
  EXPECT_NEAR(tie::exactArea2d(h), 4.0 * t * t, 1e-10);
}

TEST(ExactReachSupport, SingleIntegratorUnitDiscIsTheDisc) {
  const Eigen::VectorXd start = vec({-1.0, 2.0});
  const double t = 2.5;
  const ExactReachSupport h(singleIntegratorDisc(Eigen::Matrix2d::Identity()), start, t);
  for (int j = 0; j < 29; ++j) {
    const Eigen::Vector2d l = 0.7 * unit(0.23 * j);
    EXPECT_NEAR(h(l), l.dot(start) + t * l.norm(), 1e-12) << j;
  }
  // 720 support lines circumscribe the disc: the regular 720-gon of inradius t.
  const int K = 720;
  EXPECT_NEAR(tie::exactArea2d(h, K), K * t * t * std::tan(kPi / K), 1e-9);
  EXPECT_NEAR(tie::exactArea2d(h, K) / (kPi * t * t), 1.0, 1e-5);
}

TEST(ExactReachSupport, BallStartAddsItsRadius) {
  const Eigen::VectorXd start = vec({0.0, 1.0});
  const ExactReachSupport h(singleIntegratorDisc(Eigen::Matrix2d::Identity()), start, 1.5, 0.5);
  for (int j = 0; j < 11; ++j) {
    const Eigen::Vector2d l = unit(0.6 * j);
    EXPECT_NEAR(h(l), l.dot(start) + 2.0, 1e-12);
  }
}

// x'' = u, |u| <= 1 from x_s = (1, 2) at t = 2: q = (5, 2), e^{A s} b = (s, 1), so
// h(l) = l^T q + integral_0^2 |l1 s + l2| ds. By hand:
//   l = (1, -1):  integral |s - 1|  = 1            -> h = 3 + 1     = 4
//   l = (1, 0.5): integral (s + 1/2) = 3           -> h = 6 + 3     = 9
//   l = (3, -1):  integral |3 s - 1| = 1/6 + 25/6  -> h = 13 + 13/3 = 52/3
TEST(ExactReachSupport, DoubleIntegratorMatchesHandIntegral) {
  const Eigen::VectorXd start = vec({1.0, 2.0});
  for (int quadrature : {4000, 6, 2}) {
    // The signed integrand is linear in s, so the panel rule is exact even across the kink.
    const ExactReachSupport h(doubleIntegrator(), start, 2.0, 0.0, quadrature);
    EXPECT_NEAR((h.center() - vec({5.0, 2.0})).norm(), 0.0, 1e-13);
    EXPECT_NEAR(h(vec({1.0, -1.0})), 4.0, 1e-12) << quadrature;
    EXPECT_NEAR(h(vec({1.0, 0.5})), 9.0, 1e-12) << quadrature;
    EXPECT_NEAR(h(vec({3.0, -1.0})), 52.0 / 3.0, 1e-12) << quadrature;
  }
}

// Harmonic oscillator x1' = x2, x2' = -x1 + u: e^{A s} b = (sin s, cos s), so along l = e1 the
// input term is integral_0^5 |sin s| ds = 3 + cos 5 (a kink at pi, off the grid).
TEST(ExactReachSupport, OscillatorSupportAcrossAKink) {
  LinearSystem s = doubleIntegrator();
  s.A << 0, 1, -1, 0;
  const ExactReachSupport h(s, vec({0.0, 0.0}), 5.0);
  EXPECT_NEAR(h(vec({1.0, 0.0})), 3.0 + std::cos(5.0), 1e-11);
  // Along e2: integral_0^5 |cos s| ds = 1 + 2 + (sin 5 + 1), kinks at pi/2 and 3 pi/2.
  EXPECT_NEAR(h(vec({0.0, 1.0})), 4.0 + std::sin(5.0), 1e-11);
}

// Rotation dynamics with an ellipsoidal (disc) input: ||e^{A^T s} l|| = ||l||, so the set is a
// disc of radius t about the rotated start.
TEST(ExactReachSupport, RotatingDiscControl) {
  LinearSystem s = singleIntegratorDisc(4.0 * Eigen::Matrix2d::Identity());  // ||u|| <= 2
  s.A = Eigen::MatrixXd(2, 2);
  s.A << 0, -0.8, 0.8, 0;
  s.c = vec({0.0, 0.0});
  const Eigen::VectorXd start = vec({1.0, 0.5});
  const double t = 3.0;
  const ExactReachSupport h(s, start, t);
  const Eigen::VectorXd q = tie::matrixExponential(s.A * t) * start;
  EXPECT_NEAR((h.center() - q).norm(), 0.0, 1e-12);
  for (int j = 0; j < 13; ++j) {
    const Eigen::Vector2d l = unit(0.5 * j);
    EXPECT_NEAR(h(l), l.dot(q) + 2.0 * t, 1e-11) << j;
  }
}

TEST(ExactReachSupport, ShiftedBoxMiddleAndDriftMoveTheCentre) {
  LinearSystem s = singleIntegratorBox();
  s.controls = ControlSet::makeBox(vec({0.0, -1.0}), vec({2.0, 3.0}));  // middle (1, 1)
  s.c = vec({0.5, -0.25});
  const ExactReachSupport h(s, vec({0.0, 0.0}), 2.0);
  EXPECT_NEAR((h.center() - vec({3.0, 1.5})).norm(), 0.0, 1e-12);
  EXPECT_NEAR(h(vec({1.0, 0.0})), 3.0 + 2.0, 1e-12);  // half-width 1
  EXPECT_NEAR(h(vec({0.0, 1.0})), 1.5 + 4.0, 1e-12);  // half-width 2
}

TEST(ExactReachSupport, ReversedSystemGivesBackwardCentre) {
  const LinearSystem s = doubleIntegrator();
  const LinearSystem r = ExactReachSupport::reversed(s);
  const Eigen::VectorXd goal = vec({3.0, 1.0});
  const ExactReachSupport h(r, goal, 2.0);
  // A state x reaches the goal at t = 2 with u = 0 iff e^{2A} x = goal: x = (1, 1).
  EXPECT_NEAR((h.center() - vec({1.0, 1.0})).norm(), 0.0, 1e-13);
  // Backward along (1, -1): e^{-A s}(-b) = (s, -1), integral_0^2 |s + 1| = 4; l^T q = 0.
  EXPECT_NEAR(h(vec({1.0, -1.0})), 4.0, 1e-12);
}

TEST(ExactReachSupport, BadInput) {
  EXPECT_THROW(ExactReachSupport(doubleIntegrator(), vec({1.0}), 1.0), tie::InputError);
  EXPECT_THROW(ExactReachSupport(doubleIntegrator(), vec({1.0, 0.0}), -1.0), tie::InputError);
  EXPECT_THROW(ExactReachSupport(doubleIntegrator(), vec({1.0, 0.0}), 1.0, -0.1), tie::InputError);
  EXPECT_THROW(ExactReachSupport(doubleIntegrator(), vec({1.0, 0.0}), 1.0, 0.0, 1),
               tie::InputError);
  const ExactReachSupport h(doubleIntegrator(), vec({1.0, 0.0}), 1.0);
  EXPECT_THROW(h(vec({1.0, 0.0, 0.0})), tie::InputError);
  LinearSystem three;
  three.A = Eigen::MatrixXd::Zero(3, 3);
  three.B = Eigen::MatrixXd::Identity(3, 3);
  three.c = Eigen::VectorXd::Zero(3);
  three.controls = ControlSet::makeBox(vec({-1, -1, -1}), vec({1, 1, 1}));
  EXPECT_THROW(tie::exactArea2d(ExactReachSupport(three, vec({0, 0, 0}), 1.0)), tie::InputError);
}

TEST(ExactReachSupport, TimeZeroIsTheStart) {
  const ExactReachSupport h(doubleIntegrator(), vec({1.0, 2.0}), 0.0);
  EXPECT_DOUBLE_EQ(h(vec({2.0, 1.0})), 4.0);
  EXPECT_EQ(tie::exactArea2d(h), 0.0);
}

// ---------------------------------------------------------------- (2) areas

TEST(Area2d, ExactAreaOfAnEllipse) {
  const double a = 2.0, b = 0.5, t = 1.3;
  Eigen::Matrix2d shape;
  shape << a * a, 0, 0, b * b;
  const Eigen::Matrix2d R = Eigen::Rotation2Dd(0.4).toRotationMatrix();
  const ExactReachSupport h(singleIntegratorDisc(R * shape * R.transpose()), vec({1, 1}), t);
  EXPECT_NEAR(tie::exactArea2d(h) / (kPi * a * b * t * t), 1.0, 1e-4);
}

TEST(Area2d, IntersectionAreaOfOneEllipse) {
  Eigen::Matrix2d Q;
  Q << 4.0, 1.2, 1.2, 1.0;
  const tie::ReachSet set({tie::Ellipsoid(vec({1.0, -2.0}), Q)});
  const double area = kPi * std::sqrt(Q.determinant());
  EXPECT_NEAR(tie::intersectionArea2d(set, Eigen::Vector2d(1.0, -2.0)) / area, 1.0, 1e-10);
  // Any interior point gives the same area.
  EXPECT_NEAR(tie::intersectionArea2d(set, Eigen::Vector2d(2.5, -1.7)) / area, 1.0, 1e-8);
}

TEST(Area2d, IntersectionOfTwoEllipsesMatchesGridCounting) {
  Eigen::Matrix2d Q1, Q2;
  Q1 << 4.0, 0.0, 0.0, 1.0;
  Q2 << 1.0, 0.6, 0.6, 2.25;
  const tie::Ellipsoid e1(vec({0.0, 0.0}), Q1), e2(vec({0.6, 0.3}), Q2);
  const tie::ReachSet set({e1, e2});
  const double area = tie::intersectionArea2d(set, Eigen::Vector2d(0.3, 0.1));
  // Count cell midpoints of a 2000 x 2000 grid over [-2, 2] x [-1.5, 2].
  const int cells = 2000;
  const double x0 = -2.0, y0 = -1.5, w = 4.0 / cells, hgt = 3.5 / cells;
  long inside = 0;
  Eigen::VectorXd x(2);
  for (int i = 0; i < cells; ++i) {
    for (int j = 0; j < cells; ++j) {
      x << x0 + (i + 0.5) * w, y0 + (j + 0.5) * hgt;
      if (e1.normalizedDistance2(x) <= 1.0 && e2.normalizedDistance2(x) <= 1.0) ++inside;
    }
  }
  const double counted = inside * w * hgt;
  EXPECT_NEAR(area / counted, 1.0, 1e-3);
  EXPECT_LT(area, std::min(kPi * 2.0, kPi * std::sqrt(Q2.determinant())));
}

TEST(Area2d, ExactAndIntersectionAgreeOnTheSameEllipse) {
  Eigen::Matrix2d Q;
  Q << 2.0, -0.7, -0.7, 0.9;
  const ExactReachSupport h(singleIntegratorDisc(Q), vec({0.0, 0.0}), 1.0);
  const tie::ReachSet set({tie::Ellipsoid(vec({0.0, 0.0}), Q)});
  EXPECT_NEAR(tie::exactArea2d(h) / tie::intersectionArea2d(set, Eigen::Vector2d::Zero()), 1.0,
              1e-4);
}

TEST(Area2d, PointOutsideAMemberIsAnError) {
  const tie::ReachSet set(
      {tie::Ellipsoid::ball(vec({0.0, 0.0}), 1.0), tie::Ellipsoid::ball(vec({3.0, 0.0}), 1.0)});
  EXPECT_THROW(tie::intersectionArea2d(set, Eigen::Vector2d(0.0, 0.0)), tie::EngineError);
}

// ---------------------------------------------------------------- (3) soundness

void expectContainsExact(const tie::ReachSet& set, const ExactReachSupport& exact,
                         const std::string& label) {
  const int K = 720;
  std::vector<Eigen::Vector2d> dirs;
  std::vector<double> h;
  for (int j = 0; j < K; ++j) {
    dirs.push_back(unit(2.0 * kPi * j / K));
    h.push_back(exact(dirs.back()));
  }
  for (std::size_t m = 0; m < set.members().size(); ++m) {
    const tie::Ellipsoid& e = set.members()[m];
    const Eigen::MatrixXd Q = e.shape();
    double worst = std::numeric_limits<double>::infinity();
    for (int j = 0; j < K; ++j) {
      const Eigen::VectorXd l = dirs[j];
      worst = std::min(worst, std::sqrt(l.dot(Q * l)) + l.dot(e.center()) - h[j]);
    }
    EXPECT_GE(worst, -1e-9) << label << ", member " << m;
  }
}

TEST(Soundness, StoredForwardSetsContainTheExactSet) {
  const tie::Problem problem = toy2d();
  for (int directions : {0, 4, tie::kDefaultDirections, 16}) {
    tie::ReachOptions options = toy2dOptions();
    options.directions = directions;
    const tie::ReachLibrary lib = tie::ReachLibrary::build(problem, options);
    for (int k : {1, 2, 3, 5, 10, 17, 20, 33, 50, 64, 80, 101, 150, 200, 250, 300}) {
      if (k > lib.lastIndex()) continue;
      const ExactReachSupport exact(problem.system, problem.start, k * lib.delta());
      expectContainsExact(
          lib.forward(k), exact,
          "directions " + std::to_string(directions) + ", k = " + std::to_string(k));
    }
  }
}

TEST(Soundness, StoredBackwardSetsContainTheExactSet) {
  const tie::Problem problem = toy2d();
  const tie::ReachLibrary lib = tie::ReachLibrary::build(problem, toy2dOptions());
  const LinearSystem reversed = ExactReachSupport::reversed(problem.system);
  const tie::AxisEllipsoid& goal =
      lib.inflatedGoal();  // a ball: toy2d's goal is on every coordinate
  for (int k : {0, 1, 4, 10, 25, 50, 80, 120, 200, 300}) {
    if (k > lib.lastIndex()) continue;
    const ExactReachSupport exact(reversed, goal.center, k * lib.delta(), goal.axes[0]);
    expectContainsExact(lib.backward(k), exact, "backward k = " + std::to_string(k));
  }
}

TEST(Soundness, SphereContainsTheExactSet) {
  const tie::Problem problem = toy2d();
  tie::ReachOptions options = toy2dOptions();
  options.method = tie::ReachMethod::sphere;
  const tie::ReachLibrary lib = tie::ReachLibrary::build(problem, options);
  for (int k : {1, 10, 50, 80, 200}) {
    const ExactReachSupport exact(problem.system, problem.start, k * lib.delta());
    expectContainsExact(lib.forward(k), exact, "sphere, k = " + std::to_string(k));
  }
}

// ---------------------------------------------------------------- (4) acceptance

std::vector<tie::TightnessRow> measure(tie::ReachMethod method, int directions) {
  const tie::Problem problem = toy2d();
  tie::ReachOptions options = toy2dOptions();
  options.method = method;
  options.directions = directions;
  return tie::measureTightness(problem, options, {2.0, 5.0, 8.0});
}

TEST(Tightness, DefaultLibraryIsWithinTenPercentOnToy2d) {
  EXPECT_EQ(toy2dOptions().directions, tie::kDefaultDirections);
  const auto rows = measure(tie::ReachMethod::ellipsoid, tie::kDefaultDirections);
  ASSERT_EQ(rows.size(), 3u);
  const double times[] = {2.0, 5.0, 8.0};
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_NEAR(rows[i].t, times[i], 1e-9);
    EXPECT_GE(rows[i].ratio, 1.0) << "t = " << rows[i].t;  // sound: never below the exact area
    EXPECT_LE(rows[i].ratio, 1.10) << "t = " << rows[i].t;
  }
}

TEST(Tightness, TraceOnlyAndSphereAreLooser) {
  const auto best = measure(tie::ReachMethod::ellipsoid, tie::kDefaultDirections);
  const auto trace = measure(tie::ReachMethod::ellipsoid, 0);
  const auto sphere = measure(tie::ReachMethod::sphere, 0);
  for (std::size_t i = 0; i < trace.size(); ++i) {
    EXPECT_GE(trace[i].ratio, 1.3) << "t = " << trace[i].t;
    EXPECT_LE(trace[i].ratio, 1.6) << "t = " << trace[i].t;
    EXPECT_GT(trace[i].ratio, best[i].ratio);
    EXPECT_GT(sphere[i].ratio, 5.0 * trace[i].ratio) << "t = " << sphere[i].t;
  }
}

TEST(Tightness, MoreDirectionsAreTighter) {
  const auto d4 = measure(tie::ReachMethod::ellipsoid, 4);
  const auto d16 = measure(tie::ReachMethod::ellipsoid, 16);
  for (std::size_t i = 0; i < d4.size(); ++i) {
    EXPECT_GE(d16[i].ratio, 1.0);
    EXPECT_LT(d16[i].ratio, d4[i].ratio);
  }
}

// The table in docs/reachability.md comes from problems/toy2d.yaml through the CLI; this test
// uses the toy2d built above. They must be the same problem.
TEST(Tightness, ProblemFileIsTheToy2dOfThisTest) {
  const std::string path = std::string(TIE_SOURCE_DIR) + "/problems/toy2d.yaml";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " does not exist";
  const tie::ProblemFile f = tie::loadProblemFile(path);
  const tie::Problem& file = f.problem;
  const tie::Problem code = toy2d();
  EXPECT_EQ(file.system.A, code.system.A);
  EXPECT_EQ(file.system.B, code.system.B);
  EXPECT_EQ(file.system.c, code.system.c);
  ASSERT_EQ(file.system.controls.kind, ControlSet::Kind::box);
  EXPECT_EQ(file.system.controls.lower, code.system.controls.lower);
  EXPECT_EQ(file.system.controls.upper, code.system.controls.upper);
  EXPECT_EQ(file.start, code.start);
  const tie::ReachOptions a = tie::ReachOptions::fromParams(f.config.tie);
  const tie::ReachOptions b = toy2dOptions();
  EXPECT_DOUBLE_EQ(a.delta, b.delta);
  EXPECT_DOUBLE_EQ(a.horizon, b.horizon);
  EXPECT_EQ(a.directions, b.directions);
  EXPECT_EQ(a.substeps, b.substeps);
  EXPECT_EQ(a.start_radius, b.start_radius);
}

TEST(Tightness, RejectsNonPlanarProblemsAndBadTimes) {
  tie::Problem problem = toy2d();
  EXPECT_THROW(tie::measureTightness(problem, toy2dOptions(), {0.0}), tie::InputError);
  EXPECT_THROW(tie::measureTightness(problem, toy2dOptions(), {}), tie::InputError);
  problem.system.A = Eigen::MatrixXd::Zero(3, 3);
  problem.system.B = Eigen::MatrixXd::Identity(3, 1);
  problem.system.c = Eigen::VectorXd::Zero(3);
  problem.start = Eigen::VectorXd::Zero(3);
  problem.goal.center = Eigen::VectorXd::Zero(3);
  EXPECT_THROW(tie::measureTightness(problem, toy2dOptions(), {2.0}), tie::InputError);
}

}  // namespace
