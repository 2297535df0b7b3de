// The shipped problems hold exactly the documented values (docs/problems.md), problem and
// suggested configuration alike.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "problem_file_cases.hpp"
#include "problem_file_support.hpp"
#include "problem_file_workspace3d_cases.hpp"
#include "test_support.hpp"
#include "tie/engine/input_error.hpp"
#include "tie/engine/problem.hpp"
#include "tie/engine/problem_file.hpp"

using problem_file_cases::appended;
using problem_file_cases::edit;
using problem_file_cases::integrator;
using problem_file_cases::kBase;
using problem_file_cases::whole;
using tie::InputError;
using tie::Problem;
using tie::test::kShippedProblems;
using tie::test::loadError;
using tie::test::problemPath;
using tie::test::readText;
using tie::test::TempDir;

// ---------------------------------------------------------------------------------------------
// The shipped problems

namespace {
// docs/problems.md: every shipped problem uses step 0.05 s, 1 to 20 steps, selection radius 0.2,
// pruning radius 0.1, goal bias 0.05, n_s 10, delta 0.1 and the default directions.
void expectSharedParameters(const Problem& p, double horizon) {
  const tie::PlanConfig c = tie::loadProblemFile(p.source).config;
  EXPECT_EQ(c.planner.step, 0.05);
  EXPECT_EQ(c.planner.min_steps, 1);
  EXPECT_EQ(c.planner.max_steps, 20);
  EXPECT_EQ(c.planner.selection_radius, 0.2);
  EXPECT_EQ(c.planner.pruning_radius, 0.1);
  EXPECT_EQ(c.planner.goal_bias, 0.05);
  EXPECT_EQ(c.tie.delta, 0.1);
  EXPECT_EQ(c.tie.n_s, 10);
  EXPECT_EQ(c.tie.horizon, horizon);
  EXPECT_EQ(c.tie.directions, tie::kDefaultDirections);
}

}  // namespace

TEST(ShippedProblems, Toy2d) {
  const Problem p = tie::loadProblem(problemPath("toy2d"));
  EXPECT_EQ(p.name, "toy2d");
  EXPECT_FALSE(p.description.empty());
  EXPECT_EQ(p.source, problemPath("toy2d"));
  ASSERT_EQ(p.dimension(), 2);
  ASSERT_EQ(p.system.controlDimension(), 1);
  Eigen::MatrixXd A(2, 2);
  A << 0.0, 0.5, -0.1, 0.2;
  EXPECT_EQ(p.system.A, A);
  EXPECT_EQ(p.system.B, Eigen::Vector2d(0.0, 1.0));
  EXPECT_EQ(p.system.c, Eigen::Vector2d::Zero());
  EXPECT_EQ(p.system.controls.kind, tie::ControlSet::Kind::box);
  EXPECT_EQ(p.system.controls.lower, Eigen::VectorXd::Constant(1, -0.5));
  EXPECT_EQ(p.system.controls.upper, Eigen::VectorXd::Constant(1, 0.5));
  EXPECT_EQ(p.state_bounds.lower, Eigen::Vector2d(-5, -3));
  EXPECT_EQ(p.state_bounds.upper, Eigen::Vector2d(5, 3));
  EXPECT_EQ(p.start, Eigen::Vector2d(-3, 0));
  EXPECT_EQ(p.goal.center, Eigen::Vector2d(3, 0));
  EXPECT_EQ(p.goal.radius, 0.5);
  ASSERT_EQ(p.obstacles.state_boxes.size(), 1u);
  EXPECT_EQ(p.obstacles.state_boxes[0].lower, Eigen::Vector2d(-1, 0.5));
  EXPECT_EQ(p.obstacles.state_boxes[0].upper, Eigen::Vector2d(1, 2.5));
  EXPECT_FALSE(p.obstacles.workspace.has_value());
  expectSharedParameters(p, 30.0);
}

TEST(ShippedProblems, Eightd) {
  const Problem p = tie::loadProblem(problemPath("eightd"));
  EXPECT_EQ(p.name, "eightd");
  ASSERT_EQ(p.dimension(), 8);
  ASSERT_EQ(p.system.controlDimension(), 4);
  Eigen::Matrix2d A2;
  A2 << 0.0, 0.5, -0.1, 0.2;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(8, 8), B = Eigen::MatrixXd::Zero(8, 4);
  for (int k = 0; k < 4; ++k) {
    A.block<2, 2>(2 * k, 2 * k) = A2;
    B(2 * k + 1, k) = 1.0;
  }
  EXPECT_EQ(p.system.A, A);
  EXPECT_EQ(p.system.B, B);
  EXPECT_EQ(p.system.c, Eigen::VectorXd::Zero(8));
  EXPECT_EQ(p.system.controls.lower, Eigen::VectorXd::Constant(4, -1));
  EXPECT_EQ(p.system.controls.upper, Eigen::VectorXd::Constant(4, 1));
  Eigen::VectorXd lo(8), hi(8), start(8), goal(8), olo(8), ohi(8);
  lo << -5, -3, -5, -3, -5, -3, -5, -3;
  hi << 5, 3, 5, 3, 5, 3, 5, 3;
  start << -2, 0, 0, 0, 0, 0, 0, 0;
  goal << 2, 0, 0, 0, 0, 0, 0, 0;
  olo << -1, 0.5, -1, -1, -1, -1, -1, -1;
  ohi << 1, 2.5, 1, 1, 1, 1, 1, 1;
  EXPECT_EQ(p.state_bounds.lower, lo);
  EXPECT_EQ(p.state_bounds.upper, hi);
  EXPECT_EQ(p.start, start);
  EXPECT_EQ(p.goal.center, goal);
  EXPECT_EQ(p.goal.radius, 1.0);
  ASSERT_EQ(p.obstacles.state_boxes.size(), 1u);
  EXPECT_EQ(p.obstacles.state_boxes[0].lower, olo);
  EXPECT_EQ(p.obstacles.state_boxes[0].upper, ohi);
  EXPECT_FALSE(p.obstacles.workspace.has_value());
  expectSharedParameters(p, 30.0);
}

TEST(ShippedProblems, Moonlander) {
  const Problem p = tie::loadProblem(problemPath("moonlander"));
  EXPECT_EQ(p.name, "moonlander");
  ASSERT_EQ(p.dimension(), 4);
  ASSERT_EQ(p.system.controlDimension(), 3);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(4, 4), B = Eigen::MatrixXd::Zero(4, 3);
  A(0, 2) = 1;
  A(1, 3) = 1;
  B(2, 0) = -2;
  B(2, 1) = 1;
  B(3, 2) = 1;
  EXPECT_EQ(p.system.A, A);
  EXPECT_EQ(p.system.B, B);
  EXPECT_EQ(p.system.controls.kind, tie::ControlSet::Kind::box);
  EXPECT_EQ(p.system.controls.lower, Eigen::Vector3d(0, 0, -2));
  EXPECT_EQ(p.system.controls.upper, Eigen::Vector3d(1, 1, 2));
  EXPECT_EQ(p.state_bounds.lower, Eigen::Vector4d(-4, -5, -3, -4));
  EXPECT_EQ(p.state_bounds.upper, Eigen::Vector4d(4, 2, 3, 4));
  EXPECT_EQ(p.start, Eigen::Vector4d(0, 1, 0, -2));
  EXPECT_EQ(p.goal.center, Eigen::Vector4d(0, -4, 0, 0));
  EXPECT_EQ(p.goal.radius, 0.5);
  EXPECT_TRUE(p.obstacles.state_boxes.empty());
  ASSERT_TRUE(p.obstacles.workspace.has_value());
  const tie::Workspace& w = *p.obstacles.workspace;
  EXPECT_EQ(w.x_index, 0);
  EXPECT_EQ(w.y_index, 1);
  EXPECT_FALSE(w.heading.has_value());
  EXPECT_EQ(w.robot_size, Eigen::Vector2d(0.4, 0.3));
  ASSERT_EQ(w.boxes.size(), 2u);
  EXPECT_EQ(w.boxes[0].center, Eigen::Vector2d(0, -1.5));
  EXPECT_EQ(w.boxes[0].size, Eigen::Vector2d(1.6, 0.8));
  EXPECT_EQ(w.boxes[0].angle, 0.0);
  EXPECT_EQ(w.boxes[1].center, Eigen::Vector2d(2.0, -3.0));
  EXPECT_EQ(w.boxes[1].size, Eigen::Vector2d(1.0, 2.0));
  expectSharedParameters(p, 20.0);
}

namespace {
void expectQuadrotorDynamics(const Problem& p) {
  ASSERT_EQ(p.dimension(), 6);
  ASSERT_EQ(p.system.controlDimension(), 2);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(6, 6), B = Eigen::MatrixXd::Zero(6, 2);
  A(0, 2) = 1;
  A(1, 3) = 1;
  A(2, 5) = -9.81;
  A(5, 4) = 1;
  B(3, 0) = 1;
  B(4, 1) = 1;
  EXPECT_EQ(p.system.A, A);
  EXPECT_EQ(p.system.B, B);
  EXPECT_EQ(p.system.c, Eigen::VectorXd::Zero(6));
  EXPECT_EQ(p.system.controls.lower, Eigen::Vector2d(-1, -1));
  EXPECT_EQ(p.system.controls.upper, Eigen::Vector2d(1, 1));
  Eigen::VectorXd lo(6), hi(6), start(6), goal(6);
  lo << -4, -3, -3, -3, -2, -0.6;
  hi << 4, 3, 3, 3, 2, 0.6;
  start << -2.5, 0, 0, 0, 0, 0;
  goal << 2.5, 0, 0, 0, 0, 0;
  EXPECT_EQ(p.state_bounds.lower, lo);
  EXPECT_EQ(p.state_bounds.upper, hi);
  EXPECT_EQ(p.start, start);
  EXPECT_EQ(p.goal.center, goal);
  EXPECT_EQ(p.goal.radius, 1.0);
  EXPECT_TRUE(p.obstacles.state_boxes.empty());
  expectSharedParameters(p, 20.0);
}
}  // namespace

TEST(ShippedProblems, Quadrotor) {
  const Problem p = tie::loadProblem(problemPath("quadrotor"));
  EXPECT_EQ(p.name, "quadrotor");
  expectQuadrotorDynamics(p);
  ASSERT_TRUE(p.obstacles.workspace.has_value());
  const tie::Workspace& w = *p.obstacles.workspace;
  EXPECT_EQ(w.x_index, 0);
  EXPECT_EQ(w.y_index, 1);
  ASSERT_TRUE(w.heading.has_value());
  EXPECT_EQ(*w.heading, 5);
  EXPECT_EQ(w.robot_size, Eigen::Vector2d(0.5, 0.1));
  ASSERT_EQ(w.boxes.size(), 2u);
  EXPECT_EQ(w.boxes[0].center, Eigen::Vector2d(0, 1.25));
  EXPECT_EQ(w.boxes[0].size, Eigen::Vector2d(0.5, 3.5));
  EXPECT_EQ(w.boxes[1].center, Eigen::Vector2d(0, -2.25));
  EXPECT_EQ(w.boxes[1].size, Eigen::Vector2d(0.5, 1.5));
  // The gap between the walls is z in (-1.5, -0.5).
  EXPECT_DOUBLE_EQ(w.boxes[0].center.y() - w.boxes[0].size.y() / 2, -0.5);
  EXPECT_DOUBLE_EQ(w.boxes[1].center.y() + w.boxes[1].size.y() / 2, -1.5);
}

TEST(ShippedProblems, QuadrotorFree) {
  const Problem p = tie::loadProblem(problemPath("quadrotor_free"));
  EXPECT_EQ(p.name, "quadrotor_free");
  expectQuadrotorDynamics(p);
  EXPECT_FALSE(p.obstacles.workspace.has_value());
}

// docs/problems.md, "Integrator chains": chain<2a> is a point mass in a dimensions, a double
// integrator per axis, moving from rest at p1 = -2 to rest at p1 = 2 around a block in (p1, p2).
TEST(ShippedProblems, IntegratorChains) {
  for (int a = 2; a <= 6; ++a) {
    const int n = 2 * a;
    const std::string name = "chain" + std::to_string(n);
    SCOPED_TRACE(name);
    const Problem p = tie::loadProblem(problemPath(name));
    EXPECT_EQ(p.name, name);
    ASSERT_EQ(p.dimension(), n);
    ASSERT_EQ(p.system.controlDimension(), a);
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n), B = Eigen::MatrixXd::Zero(n, a);
    Eigen::VectorXd lo(n), hi(n), start = Eigen::VectorXd::Zero(n), goal = start;
    for (int i = 0; i < a; ++i) {
      A(2 * i, 2 * i + 1) = 1;
      B(2 * i + 1, i) = 1;
      lo.segment(2 * i, 2) << -3, -2;
      hi.segment(2 * i, 2) << 3, 2;
    }
    start[0] = -2;
    goal[0] = 2;
    EXPECT_EQ(p.system.A, A);
    EXPECT_EQ(p.system.B, B);
    EXPECT_EQ(p.system.c, Eigen::VectorXd::Zero(n));
    EXPECT_EQ(p.system.controls.kind, tie::ControlSet::Kind::box);
    EXPECT_EQ(p.system.controls.lower, Eigen::VectorXd::Constant(a, -1));
    EXPECT_EQ(p.system.controls.upper, Eigen::VectorXd::Constant(a, 1));
    EXPECT_EQ(p.state_bounds.lower, lo);
    EXPECT_EQ(p.state_bounds.upper, hi);
    EXPECT_EQ(p.start, start);
    EXPECT_EQ(p.goal.center, goal);
    EXPECT_EQ(p.goal.radius, 2.0);
    // The block: p1 in [-0.5, 0.5], p2 in [-1.5, 1.5], the bounds in every other coordinate.
    ASSERT_EQ(p.obstacles.state_boxes.size(), 1u);
    Eigen::VectorXd olo = lo, ohi = hi;
    olo[0] = -0.5;
    ohi[0] = 0.5;
    olo[2] = -1.5;
    ohi[2] = 1.5;
    EXPECT_EQ(p.obstacles.state_boxes[0].lower, olo);
    EXPECT_EQ(p.obstacles.state_boxes[0].upper, ohi);
    EXPECT_FALSE(p.obstacles.workspace || p.obstacles.workspace3d);
    expectSharedParameters(p, 20.0);
  }
}

// docs/problems.md, "quadrotor3d".
TEST(ShippedProblems, Quadrotor3d) {
  const Problem p = tie::loadProblem(problemPath("quadrotor3d"));
  EXPECT_EQ(p.name, "quadrotor3d");
  ASSERT_EQ(p.dimension(), 12);
  ASSERT_EQ(p.system.controlDimension(), 4);
  // x = [x, y, z, u, v, w, phi, theta, psi, p, q, r]; g = 9.81, m = I_x = I_y = I_z = 1.
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(12, 12), B = Eigen::MatrixXd::Zero(12, 4);
  for (int i = 0; i < 3; ++i) {
    A(i, 3 + i) = 1;      // position' = velocity
    A(6 + i, 9 + i) = 1;  // angle' = rate
    B(9 + i, 1 + i) = 1;  // rate' = torque / inertia
  }
  A(3, 7) = 9.81;   // u' = g theta
  A(4, 6) = -9.81;  // v' = -g phi
  B(5, 0) = 1;      // w' = f_t / m
  EXPECT_EQ(p.system.A, A);
  EXPECT_EQ(p.system.B, B);
  EXPECT_EQ(p.system.c, Eigen::VectorXd::Zero(12));
  EXPECT_EQ(p.system.controls.lower, Eigen::Vector4d(-1, -1, -1, -1));
  EXPECT_EQ(p.system.controls.upper, Eigen::Vector4d(1, 1, 1, 1));
  Eigen::VectorXd hi(12), start = Eigen::VectorXd::Zero(12), goal = start;
  hi << 3.5, 1, 1, 1.5, 1.5, 1.5, 0.5, 0.5, 0.5, 1.5, 1.5, 1.5;
  start[0] = -1;
  goal[0] = 2.5;
  EXPECT_EQ(p.state_bounds.lower, -hi);
  EXPECT_EQ(p.state_bounds.upper, hi);
  EXPECT_EQ(p.start, start);
  EXPECT_EQ(p.goal.center, goal);
  EXPECT_EQ(p.goal.radius, 2.0);
  EXPECT_TRUE(p.obstacles.state_boxes.empty());
  EXPECT_FALSE(p.obstacles.workspace.has_value());
  ASSERT_TRUE(p.obstacles.workspace3d.has_value());
  const tie::Workspace3d& w = *p.obstacles.workspace3d;
  EXPECT_EQ(w.position, (std::array<int, 3>{0, 1, 2}));
  EXPECT_EQ(w.roll, 6);
  EXPECT_EQ(w.pitch, 7);
  EXPECT_EQ(w.yaw, 8);
  EXPECT_EQ(w.robot_size, Eigen::Vector3d(0.5, 0.5, 0.1));
  ASSERT_EQ(w.boxes.size(), 5u);
  // The wall x in [-0.2, 0.2] leaves the window |y| < 0.75, |z| < 0.75 and covers the rest of
  // |y|, |z| <= 1.5 (beyond where the body, centred within the bounds |y|, |z| <= 1, can reach).
  const auto face = [&](int k, int axis, double sign) {
    return w.boxes[std::size_t(k)].center[axis] + sign * w.boxes[std::size_t(k)].size[axis] / 2;
  };
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(face(k, 0, -1), -0.2);
    EXPECT_EQ(face(k, 0, 1), 0.2);
    EXPECT_EQ(w.boxes[std::size_t(k)].rpy, Eigen::Vector3d::Zero());
  }
  EXPECT_EQ(face(0, 1, -1), -1.5);
  EXPECT_EQ(face(0, 1, 1), -0.75);
  EXPECT_EQ(face(1, 1, -1), 0.75);
  EXPECT_EQ(face(1, 1, 1), 1.5);
  EXPECT_EQ(face(2, 2, -1), 0.75);
  EXPECT_EQ(face(2, 2, 1), 1.5);
  EXPECT_EQ(face(3, 2, -1), -1.5);
  EXPECT_EQ(face(3, 2, 1), -0.75);
  for (const int k : {2, 3}) {
    EXPECT_EQ(face(k, 1, -1), -0.75);
    EXPECT_EQ(face(k, 1, 1), 0.75);
  }
  // The pillar, turned by 45 degrees about z.
  EXPECT_EQ(w.boxes[4].center, Eigen::Vector3d(1.5, 0.6, 0));
  EXPECT_EQ(w.boxes[4].size, Eigen::Vector3d(0.4, 0.4, 3));
  EXPECT_EQ(w.boxes[4].rpy, Eigen::Vector3d(0, 0, std::numbers::pi / 4));
  expectSharedParameters(p, 20.0);
}

// Every file in problems/ is one of the problems the tests know, and all of them are valid.
TEST(ShippedProblems, EveryFileIsKnownAndValid) {
  std::vector<std::string> known = kShippedProblems, found;
  known.insert(known.end(), tie::test::kChainProblems.begin(), tie::test::kChainProblems.end());
  known.push_back(tie::test::kSpatialProblem);
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(TIE_SOURCE_DIR) + "/problems")) {
    if (entry.path().extension() == ".yaml") found.push_back(entry.path().stem().string());
  }
  std::sort(known.begin(), known.end());
  std::sort(found.begin(), found.end());
  EXPECT_EQ(found, known);
  for (const std::string& name : found) {
    EXPECT_NO_THROW(tie::validateProblem(tie::loadProblem(problemPath(name)))) << name;
    // "directions" is written only where it differs from tie::kDefaultDirections.
    const std::string text = readText(problemPath(name));
    EXPECT_EQ(text.find("directions"), std::string::npos) << name;
    EXPECT_NE(text.find("description:"), std::string::npos) << name;
  }
}
