// Problem files: the shipped problems hold exactly the documented values (docs/problems.md), every
// kind of bad input gets its exact one-line message (docs/problem-files.md; users script against
// these strings; the cases are the tables of problem_file_cases.hpp), and no edit of a valid file
// makes the reader fail in any other way than with InputError.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "problem_file_cases.hpp"
#include "problem_file_workspace3d_cases.hpp"
#include "test_support.hpp"
#include "tie/engine/input_error.hpp"
#include "tie/engine/problem.hpp"
#include "tie/engine/problem_file.hpp"

namespace fs = std::filesystem;
using problem_file_cases::appended;
using problem_file_cases::edit;
using problem_file_cases::integrator;
using problem_file_cases::kBase;
using problem_file_cases::whole;
using tie::InputError;
using tie::Problem;
using tie::test::kShippedProblems;
using tie::test::problemPath;

namespace {

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A fresh directory per test, removed afterwards.
class TempDir {
 public:
  TempDir() {
    const auto* info = testing::UnitTest::GetInstance()->current_test_info();
    std::string name = "tie_problem_file_" + std::string(info->test_suite_name()) + "_" +
                       info->name() + "_" + std::to_string(std::random_device{}());
    std::replace(name.begin(), name.end(), '/', '_');  // parameterised tests: "Keys/Suite"
    path_ = fs::path(testing::TempDir()) / name;
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  std::string write(const std::string& name, const std::string& text) const {
    const std::string p = (path_ / name).string();
    std::ofstream out(p, std::ios::binary);
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    return p;
  }
  std::string path() const { return path_.string(); }

 private:
  fs::path path_;
};

// The message of the InputError that loading `text` from a file "bad.yaml" throws, with the
// temporary directory cut off the front: "bad.yaml:4: dynamics.B: ...".
std::string loadError(const std::string& text) {
  TempDir dir;
  const std::string path = dir.write("bad.yaml", text);
  try {
    tie::loadProblem(path);
  } catch (const InputError& e) {
    const std::string msg = e.what();
    const std::string prefix = dir.path() + "/";
    EXPECT_EQ(msg.rfind(prefix, 0), 0u) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    return msg.substr(prefix.size());
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not an InputError: " << e.what();
    return "";
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return "";
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// The shipped problems

namespace {
// docs/problems.md: every shipped problem uses step 0.05 s, 1 to 20 steps, selection radius 0.2,
// pruning radius 0.1, goal bias 0.05, n_s 10, delta 0.1 and the default directions.
void expectSharedParameters(const Problem& p, double horizon) {
  EXPECT_EQ(p.planner.step, 0.05);
  EXPECT_EQ(p.planner.min_steps, 1);
  EXPECT_EQ(p.planner.max_steps, 20);
  EXPECT_EQ(p.planner.selection_radius, 0.2);
  EXPECT_EQ(p.planner.pruning_radius, 0.1);
  EXPECT_EQ(p.planner.goal_bias, 0.05);
  EXPECT_EQ(p.tie.delta, 0.1);
  EXPECT_EQ(p.tie.n_s, 10);
  EXPECT_EQ(p.tie.horizon, horizon);
  EXPECT_EQ(p.tie.directions, tie::kDefaultDirections);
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
  for (const auto& entry : fs::directory_iterator(std::string(TIE_SOURCE_DIR) + "/problems")) {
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

// ---------------------------------------------------------------------------------------------
// What a valid file can say

TEST(ProblemFile, Defaults) {
  const Problem p = tie::parseProblem(kBase, "base.yaml");
  EXPECT_EQ(p.source, "base.yaml");
  EXPECT_EQ(p.description, "");
  EXPECT_EQ(p.system.c, Eigen::Vector2d::Zero());
  EXPECT_TRUE(p.obstacles.state_boxes.empty());
  EXPECT_FALSE(p.obstacles.workspace.has_value());
  const tie::PlannerParams planner;
  EXPECT_EQ(p.planner.step, planner.step);
  EXPECT_EQ(p.planner.min_steps, planner.min_steps);
  EXPECT_EQ(p.planner.max_steps, planner.max_steps);
  EXPECT_EQ(p.planner.selection_radius, planner.selection_radius);
  EXPECT_EQ(p.planner.pruning_radius, planner.pruning_radius);
  EXPECT_EQ(p.planner.goal_bias, planner.goal_bias);
  EXPECT_EQ(p.tie.delta, 0.1);
  EXPECT_EQ(p.tie.n_s, 10);
  EXPECT_EQ(p.tie.horizon, 30.0);
  EXPECT_EQ(p.tie.directions, tie::kDefaultDirections);
}

TEST(ProblemFile, EveryOptionalField) {
  const Problem p = tie::parseProblem(
      edit("  B: [[0.0], [1.0]]\n", "  B: [[0.0], [1.0]]\n  c: [0.25, -1e-3]\n").text() +
          "description: |\n"
          "  two lines\n"
          "  of text\n"
          "obstacles:\n"
          "  state_boxes: []\n"
          "  workspace:\n"
          "    position: [1, 0]\n"
          "    robot: {size: [1, 2]}\n"
          "    boxes:\n"
          "      - {center: [0, 0], size: [0.5, 0.5], angle: 0.3}\n"
          "planner: {step: 0.1, min_steps: 2, max_steps: 2, selection_radius: 1,\n"
          "          pruning_radius: 0.5, goal_bias: 1}\n"
          "tie: {delta: 0.25, n_s: 1, horizon: +12.5, directions: 0}\n",
      "full.yaml");
  EXPECT_EQ(p.description, "two lines\nof text\n");
  EXPECT_EQ(p.system.c, Eigen::Vector2d(0.25, -1e-3));
  ASSERT_TRUE(p.obstacles.workspace.has_value());
  EXPECT_EQ(p.obstacles.workspace->x_index, 1);
  EXPECT_EQ(p.obstacles.workspace->y_index, 0);
  EXPECT_EQ(p.obstacles.workspace->robot_size, Eigen::Vector2d(1, 2));
  ASSERT_EQ(p.obstacles.workspace->boxes.size(), 1u);
  EXPECT_EQ(p.obstacles.workspace->boxes[0].angle, 0.3);
  EXPECT_EQ(p.planner.step, 0.1);
  EXPECT_EQ(p.planner.min_steps, 2);
  EXPECT_EQ(p.planner.max_steps, 2);
  EXPECT_EQ(p.planner.selection_radius, 1.0);
  EXPECT_EQ(p.planner.pruning_radius, 0.5);
  EXPECT_EQ(p.planner.goal_bias, 1.0);
  EXPECT_EQ(p.tie.delta, 0.25);
  EXPECT_EQ(p.tie.n_s, 1);
  EXPECT_EQ(p.tie.horizon, 12.5);
  EXPECT_EQ(p.tie.directions, 0);
}

TEST(ProblemFile, EllipsoidControls) {
  const Problem p = tie::parseProblem(
      edit("  box: {lower: [-0.5], upper: [0.5]}", "  ellipsoid: {center: [0.1], shape: [[0.25]]}")
          .text(),
      "e.yaml");
  EXPECT_EQ(p.system.controls.kind, tie::ControlSet::Kind::ellipsoid);
  EXPECT_EQ(p.system.controls.center, Eigen::VectorXd::Constant(1, 0.1));
  EXPECT_EQ(p.system.controls.shape, Eigen::MatrixXd::Constant(1, 1, 0.25));
}

TEST(ProblemFile, BlockStyleAndAnchors) {
  const Problem p = tie::parseProblem(
      "name: block\n"
      "dynamics:\n"
      "  A:\n"
      "    - [0.0, 0.5]\n"
      "    - - -0.1\n"
      "      - 0.2\n"
      "  B: [[0.0], [1.0]]\n"
      "controls:\n"
      "  box:\n"
      "    lower: &lo [-0.5]\n"
      "    upper: [0.5]\n"
      "state_bounds:\n"
      "  lower: [-5, -3]\n"
      "  upper: [5, 3]\n"
      "start: [-3, 0]\n"
      "goal:\n"
      "  center: [3, 0]\n"
      "  radius: 0.5\n",
      "block.yaml");
  EXPECT_EQ(p.system.A(1, 0), -0.1);
  EXPECT_EQ(p.system.controls.lower[0], -0.5);
}

TEST(ProblemFile, Dimension64IsAllowed) {
  const Problem p = tie::parseProblem(integrator(64, 2), "big.yaml");
  EXPECT_EQ(p.dimension(), 64);
  EXPECT_EQ(p.system.controlDimension(), 2);
}

TEST(ProblemFile, NameIsAnyScalar) {
  EXPECT_EQ(tie::parseProblem(edit("name: t", "name: 2d").text(), "x").name, "2d");
}

TEST(ProblemFile, IntegerWithPlusSign) {
  EXPECT_EQ(tie::parseProblem(appended("tie: {n_s: +7}\n").text(), "x").tie.n_s, 7);
}

TEST(ProblemFile, Utf8WithByteOrderMark) {
  // UTF-8 text, with a byte-order mark, is fine.
  const Problem p =
      tie::parseProblem("\xef\xbb\xbf" + edit("name: t", "name: caf\xc3\xa9").text(), "u.yaml");
  EXPECT_EQ(p.name, "caf\xc3\xa9");
}

TEST(ProblemFile, InStateBoxObstacle) {
  const Problem toy = tie::loadProblem(problemPath("toy2d"));
  EXPECT_TRUE(toy.inStateBoxObstacle(Eigen::Vector2d(0, 1)));
  EXPECT_TRUE(toy.inStateBoxObstacle(Eigen::Vector2d(1, 2.5)));   // closed: the corner counts
  EXPECT_TRUE(toy.inStateBoxObstacle(Eigen::Vector2d(-1, 0.5)));  // and the other corner
  EXPECT_FALSE(toy.inStateBoxObstacle(Eigen::Vector2d(1.001, 1)));
  EXPECT_FALSE(toy.inStateBoxObstacle(Eigen::Vector2d(0, 0.499)));
  EXPECT_FALSE(toy.inStateBoxObstacle(toy.start));
  EXPECT_FALSE(toy.inStateBoxObstacle(Eigen::Vector2d(10, 10)));  // outside the bounds too
  Problem two = toy;
  two.obstacles.state_boxes.push_back({Eigen::Vector2d(3, -1), Eigen::Vector2d(4, 1)});
  EXPECT_TRUE(two.inStateBoxObstacle(Eigen::Vector2d(3.5, 0)));
  const Problem quad = tie::loadProblem(problemPath("quadrotor"));
  EXPECT_FALSE(quad.inStateBoxObstacle(Eigen::VectorXd::Zero(6)));  // workspace boxes only
}

// ---------------------------------------------------------------------------------------------
// Bad input: every case of problem_file_cases.hpp gets its exact message

namespace {

using problem_file_cases::AcceptedCase;
using problem_file_cases::ErrorCase;
using problem_file_cases::InCodeCase;

template <class Case>
std::string caseName(const testing::TestParamInfo<Case>& info) {
  return info.param.name;
}

}  // namespace

class BadProblemFile : public testing::TestWithParam<ErrorCase> {};

TEST_P(BadProblemFile, ExactMessage) {
  EXPECT_EQ(loadError(GetParam().yaml.text()), GetParam().message);
}

INSTANTIATE_TEST_SUITE_P(Bytes, BadProblemFile, testing::ValuesIn(problem_file_cases::kByteErrors),
                         caseName<ErrorCase>);
INSTANTIATE_TEST_SUITE_P(Keys, BadProblemFile, testing::ValuesIn(problem_file_cases::kKeyErrors),
                         caseName<ErrorCase>);
INSTANTIATE_TEST_SUITE_P(Types, BadProblemFile, testing::ValuesIn(problem_file_cases::kTypeErrors),
                         caseName<ErrorCase>);
INSTANTIATE_TEST_SUITE_P(Dimensions, BadProblemFile,
                         testing::ValuesIn(problem_file_cases::kDimensionErrors),
                         caseName<ErrorCase>);
INSTANTIATE_TEST_SUITE_P(Values, BadProblemFile,
                         testing::ValuesIn(problem_file_cases::kValueErrors), caseName<ErrorCase>);
INSTANTIATE_TEST_SUITE_P(Workspace3d, BadProblemFile,
                         testing::ValuesIn(problem_file_cases::kWorkspace3dErrors),
                         caseName<ErrorCase>);

// parseGeneratedProblem (YAML written from values given in code, the Python module's
// tie.Problem): the same checks and messages as a file, without the line.
class BadGeneratedProblem : public testing::TestWithParam<ErrorCase> {};

TEST_P(BadGeneratedProblem, FileMessageWithoutTheLine) {
  const std::string& file_message = GetParam().message;
  ASSERT_EQ(file_message.rfind("bad.yaml:", 0), 0u) << file_message;
  std::string expected = file_message;
  const std::size_t digits = expected.find_first_not_of("0123456789", 9);
  if (digits > 9 && expected.compare(digits, 2, ": ") == 0) expected.erase(8, digits - 8);
  try {
    tie::parseGeneratedProblem(GetParam().yaml.text(), "bad.yaml");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), expected);
  }
}

INSTANTIATE_TEST_SUITE_P(Keys, BadGeneratedProblem,
                         testing::ValuesIn(problem_file_cases::kKeyErrors), caseName<ErrorCase>);
INSTANTIATE_TEST_SUITE_P(Types, BadGeneratedProblem,
                         testing::ValuesIn(problem_file_cases::kTypeErrors), caseName<ErrorCase>);
INSTANTIATE_TEST_SUITE_P(Values, BadGeneratedProblem,
                         testing::ValuesIn(problem_file_cases::kValueErrors), caseName<ErrorCase>);
INSTANTIATE_TEST_SUITE_P(Workspace3d, BadGeneratedProblem,
                         testing::ValuesIn(problem_file_cases::kWorkspace3dErrors),
                         caseName<ErrorCase>);

TEST(GeneratedProblem, HasNoSource) {
  const Problem p = tie::parseGeneratedProblem(kBase, "problem");
  EXPECT_EQ(p.source, "");
  EXPECT_EQ(p.name, tie::parseProblem(kBase, "x").name);
}

class EdgeProblemFile : public testing::TestWithParam<AcceptedCase> {};

TEST_P(EdgeProblemFile, Loads) {
  TempDir dir;
  EXPECT_NO_THROW(tie::loadProblem(dir.write("ok.yaml", GetParam().yaml.text())));
}

INSTANTIATE_TEST_SUITE_P(Accepted, EdgeProblemFile,
                         testing::ValuesIn(problem_file_cases::kAcceptedFiles),
                         caseName<AcceptedCase>);
INSTANTIATE_TEST_SUITE_P(Workspace3d, EdgeProblemFile,
                         testing::ValuesIn(problem_file_cases::kWorkspace3dAccepted),
                         caseName<AcceptedCase>);

TEST(ProblemFileErrors, MissingFile) {
  TempDir dir;
  const std::string path = dir.path() + "/nope.yaml";
  try {
    tie::loadProblem(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": cannot open: No such file or directory");
  }
}

TEST(ProblemFileErrors, Directory) {
  TempDir dir;
  try {
    tie::loadProblem(dir.path());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), dir.path() + ": cannot open: Is a directory");
  }
}

TEST(ProblemFileErrors, ParseProblemNamesTheSource) {
  try {
    tie::parseProblem(edit("radius: 0.5", "radius: 0").text(), "in-memory");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "in-memory:9: goal.radius: must be positive, got 0");
  }
}

// Inputs found while fuzzing the reader (fuzz/problem_file_fuzzer.cpp), kept under
// tests/data/fuzz/problem_file/: YAML nested deeper than yaml-cpp's recursion guard allows (2000
// parser levels) is refused by that name, not as yaml-cpp's "bad file".
TEST(ProblemFileErrors, NestingTooDeep) {
  const std::string dir = std::string(TIE_SOURCE_DIR) + "/tests/data/fuzz/problem_file/";
  const std::pair<const char*, const char*> cases[] = {
      {"nested_flow_maps.yaml",
       "nested_flow_maps.yaml:1: not valid YAML: nested too deeply (column 1998)"},
      {"nested_flow_lists.yaml",
       "nested_flow_lists.yaml:3: not valid YAML: nested too deeply (column 2406)"},
  };
  for (const auto& [file, message] : cases) {
    try {
      tie::parseProblem(readText(dir + file), file);
      ADD_FAILURE() << file << ": no error";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), message);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// validateProblem: problems built in code (no line numbers)

namespace {
Problem inCodeBase() {
  Problem p = tie::parseProblem(kBase, "x");
  p.source = "";
  return p;
}
}  // namespace

TEST(ValidateProblem, AcceptsValidProblemsInCode) {
  Problem p = inCodeBase();
  EXPECT_NO_THROW(tie::validateProblem(p));
  p.obstacles.workspace = tie::Workspace{};
  p.obstacles.workspace->robot_size = Eigen::Vector2d(1, 1);
  EXPECT_NO_THROW(tie::validateProblem(p));
}

class BadProblemInCode : public testing::TestWithParam<InCodeCase> {};

TEST_P(BadProblemInCode, ExactMessage) {
  Problem q = inCodeBase();
  GetParam().change(q);
  try {
    tie::validateProblem(q);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), GetParam().message);
  }
}

INSTANTIATE_TEST_SUITE_P(InCode, BadProblemInCode,
                         testing::ValuesIn(problem_file_cases::kInCodeErrors),
                         caseName<InCodeCase>);
INSTANTIATE_TEST_SUITE_P(Workspace3d, BadProblemInCode,
                         testing::ValuesIn(problem_file_cases::kWorkspace3dInCode),
                         caseName<InCodeCase>);

// ---------------------------------------------------------------------------------------------
// Mutations of toy2d.yaml: every single edit either loads or throws InputError; the edits that
// must break the file do throw it.

namespace {

enum class Outcome { ok, input_error, other };

void PrintTo(Outcome o, std::ostream* os) {
  *os << (o == Outcome::ok ? "ok" : o == Outcome::input_error ? "input_error" : "other");
}

Outcome tryParse(const std::string& text, std::string* message = nullptr) {
  try {
    tie::parseProblem(text, "mutant.yaml");
    return Outcome::ok;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    if (message) *message = msg;
    // One line, naming the source.
    if (msg.find('\n') != std::string::npos || msg.rfind("mutant.yaml", 0) != 0) {
      if (message) *message = "badly formed message: " + msg;
      return Outcome::other;
    }
    return Outcome::input_error;
  } catch (const std::exception& e) {
    if (message) *message = std::string("other exception: ") + e.what();
    return Outcome::other;
  } catch (...) {
    if (message) *message = "unknown exception";
    return Outcome::other;
  }
}

// toy2d.yaml without its comments (so that edits hit only YAML).
std::string toy2dText() {
  std::string out;
  std::istringstream in(readText(problemPath("toy2d")));
  for (std::string line; std::getline(in, line);) {
    const auto hash = line.find(" #");
    if (!line.empty() && line[0] == '#') continue;
    if (hash != std::string::npos) line.erase(hash);
    out += line + "\n";
  }
  return out;
}

struct Match {
  std::size_t pos, len;
  std::string text;
};

bool isDigit(char c) {
  return c >= '0' && c <= '9';
}
bool isKeyChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}

// Names directly followed by ':'.
std::vector<Match> findKeys(const std::string& text) {
  std::vector<Match> out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (!isKeyChar(text[i]) || (i > 0 && isKeyChar(text[i - 1]))) continue;
    std::size_t end = i;
    while (end < text.size() && isKeyChar(text[end])) ++end;
    if (end < text.size() && text[end] == ':') out.push_back({i, end - i, text.substr(i, end - i)});
  }
  return out;
}

// Numbers ("-0.5", "20") after '[', ' ' or ','.
std::vector<Match> findNumbers(const std::string& text) {
  std::vector<Match> out;
  for (std::size_t i = 1; i < text.size(); ++i) {
    const char before = text[i - 1];
    if (before != '[' && before != ' ' && before != ',') continue;
    std::size_t end = i;
    if (end < text.size() && text[end] == '-') ++end;
    const std::size_t digits = end;
    while (end < text.size() && isDigit(text[end])) ++end;
    if (end == digits) continue;
    if (end + 1 < text.size() && text[end] == '.' && isDigit(text[end + 1])) {
      ++end;
      while (end < text.size() && isDigit(text[end])) ++end;
    }
    out.push_back({i, end - i, text.substr(i, end - i)});
    i = end;
  }
  return out;
}

// Innermost open ... close groups, e.g. "[-3, 0]" or "{center: [3, 0], radius: 0.5}".
std::vector<Match> findInnermost(const std::string& text, char open, char close) {
  std::vector<Match> out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != open) continue;
    const std::size_t end = text.find_first_of(std::string{open, close}, i + 1);
    if (end != std::string::npos && text[end] == close) {
      out.push_back({i, end + 1 - i, text.substr(i, end + 1 - i)});
    }
  }
  return out;
}

// The entries of flow mappings whose keys are in `keys`, with the ", " that separates them from
// their neighbour, so that deleting one leaves valid YAML: "lower: [-0.5], " or ", radius: 0.5".
std::vector<Match> findFlowEntries(const std::string& text, const std::vector<std::string>& keys) {
  std::vector<Match> out;
  for (const std::string& key : keys) {
    for (std::size_t i = text.find(key + ": "); i != std::string::npos;
         i = text.find(key + ": ", i + 1)) {
      if (i == 0 || (text[i - 1] != '{' && text[i - 1] != ' ')) continue;
      std::size_t end = i + key.size() + 2;
      end = text[end] == '[' ? text.find(']', end) + 1 : text.find_first_of(",}", end);
      if (text[i - 1] == '{' && text.compare(end, 2, ", ") == 0) {
        out.push_back({i, end + 2 - i, text.substr(i, end + 2 - i)});
      } else if (text[i - 1] == ' ' && i >= 2 && text[i - 2] == ',') {
        out.push_back({i - 2, end - (i - 2), text.substr(i - 2, end - (i - 2))});
      }
    }
  }
  return out;
}

std::string replaceAt(const std::string& text, const Match& m, const std::string& with) {
  return text.substr(0, m.pos) + with + text.substr(m.pos + m.len);
}

}  // namespace

TEST(Mutations, Toy2dItselfLoads) {
  std::string msg;
  EXPECT_EQ(tryParse(toy2dText(), &msg), Outcome::ok) << msg;
}

TEST(Mutations, RenamedKeys) {
  const std::string text = toy2dText();
  const auto keys = findKeys(text);
  ASSERT_GE(keys.size(), 25u);
  for (const Match& key : keys) {
    for (const std::string& renamed : {key.text + "x", key.text + "_", "x" + key.text}) {
      std::string msg;
      EXPECT_EQ(tryParse(replaceAt(text, key, renamed), &msg), Outcome::input_error)
          << key.text << " -> " << renamed << ": " << msg;
      EXPECT_NE(msg.find("unknown key '" + renamed + "'"), std::string::npos) << msg;
    }
  }
}

TEST(Mutations, DeletedKeys) {
  // Deleting a line (and the lines indented below it) must break the file exactly when the line
  // holds a required key; optional keys fall back to their defaults.
  const std::string text = toy2dText();
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  const auto indent = [](const std::string& s) { return s.find_first_not_of(' '); };
  const std::vector<std::string> optional = {
      "description",      "obstacles",      "planner",   "step", "min_steps", "max_steps",
      "selection_radius", "pruning_radius", "goal_bias", "tie",  "delta",     "n_s",
      "horizon"};
  int broke = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].find_first_not_of(' ') == std::string::npos) continue;
    std::size_t end = i + 1;
    while (end < lines.size() && indent(lines[end]) > indent(lines[i])) ++end;
    std::string mutant;
    for (std::size_t k = 0; k < lines.size(); ++k) {
      if (k < i || k >= end) mutant += lines[k] + "\n";
    }
    const std::string key =
        lines[i].substr(indent(lines[i]), lines[i].find(':') - indent(lines[i]));
    const bool is_optional = std::find(optional.begin(), optional.end(), key) != optional.end();
    std::string msg;
    const Outcome got = tryParse(mutant, &msg);
    EXPECT_NE(got, Outcome::other) << "deleting line " << i + 1 << ": " << msg;
    if (!is_optional) {
      EXPECT_EQ(got, Outcome::input_error) << "deleting line " << i + 1 << " (" << key << ")";
      ++broke;
    } else {
      EXPECT_EQ(got, Outcome::ok) << "deleting line " << i + 1 << " (" << key << "): " << msg;
    }
  }
  EXPECT_GE(broke, 10);
  // Deleting single entries of flow mappings: all of them are required.
  const auto entries = findFlowEntries(text, {"lower", "upper", "center", "radius"});
  ASSERT_GE(entries.size(), 8u);
  for (const Match& e : entries) {
    std::string msg;
    EXPECT_EQ(tryParse(replaceAt(text, e, ""), &msg), Outcome::input_error) << e.text;
    EXPECT_NE(msg.find("missing required key"), std::string::npos) << e.text << ": " << msg;
  }
}

TEST(Mutations, ReplacedValues) {
  const std::string text = toy2dText();
  // Every number (not inside the description string).
  const std::string body = text.substr(text.find("dynamics:"));
  const std::size_t offset = text.size() - body.size();
  auto numbers = findNumbers(body);
  ASSERT_GE(numbers.size(), 25u);
  const std::vector<std::string> replacements = {
      "abc",   "\"1\"", "'1'",     "[1]",   "[]",   "{a: 1}", "{}",   ".nan",
      "-.inf", ".NaN",  "~",       "null",  "true", "1e999",  "0x1F", "1_0",
      "--1",   "+-1",   "!!str 1", "*nope", "\"\"", ": ",     ",",    "- 1"};
  int count = 0;
  for (Match m : numbers) {
    m.pos += offset;
    for (const std::string& r : replacements) {
      std::string msg;
      EXPECT_EQ(tryParse(replaceAt(text, m, r), &msg), Outcome::input_error)
          << "number " << m.text << " at " << m.pos << " -> " << r << ": " << msg;
      ++count;
    }
  }
  EXPECT_GE(count, 500);
  // Integer fields given non-integers.
  for (const char* key : {"min_steps: 1", "max_steps: 20", "n_s: 10"}) {
    for (const char* r : {"1.5", "2.0", "1e1", "inf"}) {
      const std::string k = key;
      const std::string mutant = whole(text).edit(k, k.substr(0, k.find(':') + 2) + r).text();
      EXPECT_EQ(tryParse(mutant), Outcome::input_error) << key << " -> " << r;
    }
  }
  // Every list (outside the description) replaced by a scalar, a mapping, a nested list, an
  // empty list and a string.
  std::vector<Match> lists;
  for (const Match& l : findInnermost(text, '[', ']')) {
    if (l.pos >= offset) lists.push_back(l);
  }
  ASSERT_GE(lists.size(), 8u);
  for (const Match& l : lists) {
    for (const std::string& r :
         std::vector<std::string>{"7", "{x: 1}", "[" + l.text + "]", "[]", "\"" + l.text + "\""}) {
      std::string msg;
      EXPECT_EQ(tryParse(replaceAt(text, l, r), &msg), Outcome::input_error)
          << l.text << " -> " << r << ": " << msg;
    }
  }
  // Every flow mapping replaced by a scalar or a list.
  std::vector<Match> maps;
  for (const Match& m : findInnermost(text, '{', '}')) {
    if (m.pos >= offset) maps.push_back(m);
  }
  ASSERT_GE(maps.size(), 4u);
  for (const Match& m : maps) {
    for (const std::string r : {"7", "[1, 2]", "{}"}) {
      EXPECT_EQ(tryParse(replaceAt(text, m, r)), Outcome::input_error) << m.text << " -> " << r;
    }
  }
  // The name: a list or a mapping.
  for (const std::string r : {"[toy2d]", "{a: b}", "\"\""}) {
    EXPECT_EQ(tryParse(whole(text).edit("name: toy2d", "name: " + r).text()), Outcome::input_error)
        << r;
  }
}

TEST(Mutations, EveryByte) {
  // Deleting, doubling or overwriting any one byte: no crash, nothing but InputError.
  const std::string text = toy2dText();
  const char kJunk[] = "\0:[]{}-#,'\"&*!|>\t\xff\xc3 ";
  const std::string junk(kJunk, sizeof kJunk - 1);
  int errors = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    std::vector<std::string> mutants = {text.substr(0, i) + text.substr(i + 1),
                                        text.substr(0, i + 1) + text.substr(i)};
    for (const char c : junk) mutants.push_back(text.substr(0, i) + c + text.substr(i + 1));
    for (const std::string& mutant : mutants) {
      std::string msg;
      const Outcome got = tryParse(mutant, &msg);
      ASSERT_NE(got, Outcome::other) << "at byte " << i << ": " << msg;
      errors += got == Outcome::input_error;
    }
  }
  EXPECT_GT(errors, static_cast<int>(text.size()));
  // Every prefix of the file: nothing but InputError (or success, once it is complete).
  for (std::size_t len = 0; len < text.find("obstacles:"); ++len) {
    ASSERT_NE(tryParse(text.substr(0, len)), Outcome::other) << len;
  }
}
