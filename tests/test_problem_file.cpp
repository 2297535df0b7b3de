// Problem files: the shipped problems hold exactly the documented values (docs/problems.md), every
// kind of bad input gets its exact one-line message (docs/problem-files.md; users script against
// these strings), and no edit of a valid file makes the reader fail in any other way than with
// InputError.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "tie/engine/input_error.hpp"
#include "tie/engine/problem.hpp"
#include "tie/engine/problem_file.hpp"

namespace fs = std::filesystem;
using tie::InputError;
using tie::Problem;

namespace {

std::string problemPath(const std::string& name) {
  return std::string(TIE_SOURCE_DIR) + "/problems/" + name + ".yaml";
}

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
    path_ = fs::path(testing::TempDir()) /
            ("tie_problem_file_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" +
             std::to_string(std::random_device{}()));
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

// A small valid problem; the comments are the line numbers the messages below refer to.
const std::string kBase =
    "name: t\n"                                         // 1
    "dynamics:\n"                                       // 2
    "  A: [[0.0, 0.5], [-0.1, 0.2]]\n"                  // 3
    "  B: [[0.0], [1.0]]\n"                             // 4
    "controls:\n"                                       // 5
    "  box: {lower: [-0.5], upper: [0.5]}\n"            // 6
    "state_bounds: {lower: [-5, -3], upper: [5, 3]}\n"  // 7
    "start: [-3, 0]\n"                                  // 8
    "goal: {center: [3, 0], radius: 0.5}\n";            // 9

// kBase with the one occurrence of `from` replaced by `to`.
std::string edit(const std::string& from, const std::string& to, const std::string& base = kBase) {
  const auto pos = base.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  EXPECT_EQ(base.find(from, pos + 1), std::string::npos) << "ambiguous: " << from;
  if (pos == std::string::npos) return base;
  return base.substr(0, pos) + to + base.substr(pos + from.size());
}

std::string baseError(const std::string& from, const std::string& to) {
  return loadError(edit(from, to));
}

// kBase plus lines 10, 11, ...
std::string appended(const std::string& lines) {
  return kBase + lines;
}

std::string vectorText(int n, double value) {
  std::string s = "[";
  for (int i = 0; i < n; ++i) s += (i ? ", " : "") + std::to_string(value);
  return s + "]";
}

// An n-dimensional single integrator with m inputs (m <= n): x_i' = u_i.
std::string integrator(int n, int m) {
  std::string a = "[", b = "[";
  for (int i = 0; i < n; ++i) {
    a += (i ? ", " : "") + vectorText(n, 0.0);
    std::string row = "[";
    for (int j = 0; j < m; ++j) row += (j ? ", " : "") + std::string(i == j ? "1" : "0");
    b += (i ? ", " : "") + row + "]";
  }
  a += "]";
  b += "]";
  std::string text = "name: integrator\ndynamics:\n";
  text += "  A: " + a + "\n";
  text += "  B: " + b + "\n";
  text += "controls:\n";
  text += "  box: {lower: " + vectorText(m, -1) + ", upper: " + vectorText(m, 1) + "}\n";
  text += "state_bounds: {lower: " + vectorText(n, -1) + ", upper: " + vectorText(n, 1) + "}\n";
  text += "start: " + vectorText(n, 0) + "\n";
  text += "goal: {center: " + vectorText(n, 0.5) + ", radius: 0.1}\n";
  return text;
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

TEST(ShippedProblems, PassValidateProblem) {
  for (const char* name : {"toy2d", "eightd", "moonlander", "quadrotor", "quadrotor_free"}) {
    EXPECT_NO_THROW(tie::validateProblem(tie::loadProblem(problemPath(name)))) << name;
  }
}

TEST(ShippedProblems, OmitDirections) {
  // "directions" is written only where it differs from tie::kDefaultDirections.
  for (const char* name : {"toy2d", "eightd", "moonlander", "quadrotor", "quadrotor_free"}) {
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
      edit("  B: [[0.0], [1.0]]\n", "  B: [[0.0], [1.0]]\n  c: [0.25, -1e-3]\n") +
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
      edit("  box: {lower: [-0.5], upper: [0.5]}", "  ellipsoid: {center: [0.1], shape: [[0.25]]}"),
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
// Bad input: the bytes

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

TEST(ProblemFileErrors, EmptyFile) {
  const std::string msg =
      "bad.yaml: empty file (expected a mapping with the keys name, dynamics, controls, "
      "state_bounds, start and goal)";
  EXPECT_EQ(loadError(""), msg);
  EXPECT_EQ(loadError("\n\n   \n"), msg);
  EXPECT_EQ(loadError("# only a comment\n"), msg);
}

TEST(ProblemFileErrors, NotYaml) {
  EXPECT_EQ(loadError("name: t\ndynamics: [1, 2\nstart: 3\n"),
            "bad.yaml:3: not valid YAML: end of sequence flow not found (column 6)");
  EXPECT_EQ(loadError("name: 't"), "bad.yaml:1: not valid YAML: illegal EOF in scalar (column 9)");
  EXPECT_EQ(loadError("name: t\n a: b: c\n"),
            "bad.yaml:2: not valid YAML: illegal map value (column 3)");
  EXPECT_EQ(loadError(kBase + "start: [1, 2]]\n"),
            "bad.yaml:10: not valid YAML: illegal flow end (column 14)");
}

TEST(ProblemFileErrors, StrayComma) {
  // yaml-cpp 0.7 alone would loop forever on these (YAML::LoadAll) or read an empty document.
  EXPECT_EQ(loadError(",name: t\n"), "bad.yaml:1: not valid YAML: unexpected ',' (column 1)");
  EXPECT_EQ(loadError(",\n" + kBase), "bad.yaml:1: not valid YAML: unexpected ',' (column 1)");
  EXPECT_EQ(loadError("'t'\n  ,\n"), "bad.yaml:2: not valid YAML: unexpected ',' (column 3)");
  EXPECT_EQ(loadError(kBase + ",\n"),
            "bad.yaml:10: not valid YAML: end of map not found (column 1)");
}

TEST(ProblemFileErrors, BadIndentation) {
  EXPECT_EQ(loadError("  name: t\n dynamics: {}\n"),
            "bad.yaml:2: not valid YAML: text after the end of the top-level node (check the "
            "indentation)");
}

TEST(ProblemFileErrors, TwoDocuments) {
  EXPECT_EQ(loadError(kBase + "---\nname: u\n"),
            "bad.yaml:10: holds 2 YAML documents, expected one");
  EXPECT_EQ(loadError(kBase + "---\n---\nname: u\n---\n"),
            "bad.yaml:10: holds 3 YAML documents, expected one");
  // A trailing document marker alone is harmless.
  TempDir dir;
  EXPECT_NO_THROW(tie::loadProblem(dir.write("ok.yaml", kBase + "---\n")));
}

TEST(ProblemFileErrors, BinaryJunk) {
  EXPECT_EQ(loadError(std::string("name: t\ndynamics:\0\n", 19)),
            "bad.yaml:2: not a text file (it contains a NUL byte)");
  EXPECT_EQ(loadError("\x89PNG\r\n\x1a\n"), "bad.yaml:1: not a text file (it is not valid UTF-8)");
  EXPECT_EQ(loadError("name: t\nname: \xc3\x28\n"),
            "bad.yaml:2: not a text file (it is not valid UTF-8)");
  EXPECT_EQ(loadError("name: \xed\xa0\x80\n"),  // a UTF-16 surrogate
            "bad.yaml:1: not a text file (it is not valid UTF-8)");
  EXPECT_EQ(loadError("name: \xc0\xaf\n"),  // overlong '/'
            "bad.yaml:1: not a text file (it is not valid UTF-8)");
  EXPECT_EQ(loadError("name: t\x07\n"),
            "bad.yaml:1: not a text file (it contains the control character 0x07)");
  // UTF-16 text has NUL bytes.
  EXPECT_EQ(loadError(std::string("n\0a\0m\0e\0", 8)),
            "bad.yaml:1: not a text file (it contains a NUL byte)");
  // UTF-8 text, with a byte-order mark, is fine.
  const Problem p =
      tie::parseProblem("\xef\xbb\xbf" + edit("name: t", "name: caf\xc3\xa9"), "u.yaml");
  EXPECT_EQ(p.name, "caf\xc3\xa9");
}

TEST(ProblemFileErrors, TopLevelNotAMapping) {
  EXPECT_EQ(loadError("- name\n- t\n"),
            "bad.yaml:1: expected a mapping at the top level, got a list");
  EXPECT_EQ(loadError("toy2d\n"), "bad.yaml:1: expected a mapping at the top level, got 'toy2d'");
  EXPECT_EQ(loadError("~\n"),
            "bad.yaml:1: expected a mapping at the top level, got an empty value");
}

// ---------------------------------------------------------------------------------------------
// Bad input: keys

TEST(ProblemFileErrors, MissingRequiredKey) {
  EXPECT_EQ(baseError("name: t\n", ""), "bad.yaml:1: missing required key 'name'");
  EXPECT_EQ(baseError("  B: [[0.0], [1.0]]\n", ""),
            "bad.yaml:2: dynamics: missing required key 'B'");
  EXPECT_EQ(baseError("start: [-3, 0]\n", ""), "bad.yaml:1: missing required key 'start'");
  EXPECT_EQ(baseError(", radius: 0.5}", "}"), "bad.yaml:9: goal: missing required key 'radius'");
  EXPECT_EQ(baseError("{lower: [-5, -3], upper: [5, 3]}", "{lower: [-5, -3]}"),
            "bad.yaml:7: state_bounds: missing required key 'upper'");
  EXPECT_EQ(loadError(appended("obstacles:\n  workspace:\n    position: [0, 1]\n")),
            "bad.yaml:11: obstacles.workspace: missing required key 'robot'");
}

TEST(ProblemFileErrors, UnknownKey) {
  EXPECT_EQ(loadError(appended("tie:\n  horizn: 30\n")),
            "bad.yaml:11: tie: unknown key 'horizn' (did you mean 'horizon'?)");
  EXPECT_EQ(baseError("dynamics:", "dynamcs:"),
            "bad.yaml:2: unknown key 'dynamcs' (did you mean 'dynamics'?)");
  EXPECT_EQ(baseError("start:", "Start:"),
            "bad.yaml:8: unknown key 'Start' (did you mean 'start'?)");
  EXPECT_EQ(baseError("  B:", "  b:"), "bad.yaml:4: dynamics: unknown key 'b' (did you mean 'B'?)");
  EXPECT_EQ(baseError("radius:", "raduis:"),
            "bad.yaml:9: goal: unknown key 'raduis' (did you mean 'radius'?)");
  EXPECT_EQ(loadError(appended("planner: {min_step: 2}\n")),
            "bad.yaml:10: planner: unknown key 'min_step' (did you mean 'min_steps'?)");
  EXPECT_EQ(loadError(appended("colour: red\n")),
            "bad.yaml:10: unknown key 'colour' (expected one of: name, description, dynamics, "
            "controls, state_bounds, start, goal, obstacles, planner, tie)");
  EXPECT_EQ(baseError("  A:", "  D: [[1]]\n  A:"),
            "bad.yaml:3: dynamics: unknown key 'D' (expected one of: A, B, c)");
  EXPECT_EQ(
      loadError(appended("obstacles:\n  state_boxes:\n    - {lower: [4, 2], uper: [5, 3]}\n")),
      "bad.yaml:12: obstacles.state_boxes[0]: unknown key 'uper' (did you mean 'upper'?)");
  EXPECT_EQ(loadError(appended("obstacles:\n  workspace:\n    position: [0, 1]\n"
                               "    robot: {size: [1, 1]}\n    boxes:\n"
                               "      - {center: [1, 1], size: [1, 1], angel: 1}\n")),
            "bad.yaml:15: obstacles.workspace.boxes[0]: unknown key 'angel' (did you mean "
            "'angle'?)");
}

TEST(ProblemFileErrors, DuplicateKey) {
  EXPECT_EQ(loadError(appended("start: [-3, 0]\n")),
            "bad.yaml:10: duplicate key 'start' (first given at line 8)");
  EXPECT_EQ(baseError("upper: [0.5]", "lower: [1]"),
            "bad.yaml:6: controls.box: duplicate key 'lower' (first given at line 6)");
}

TEST(ProblemFileErrors, KeyNotAName) {
  EXPECT_EQ(loadError(appended("? [a, b]\n: 1\n")),
            "bad.yaml:10: keys must be plain names, got a list");
}

// ---------------------------------------------------------------------------------------------
// Bad input: types

TEST(ProblemFileErrors, WrongType) {
  EXPECT_EQ(baseError("radius: 0.5", "radius: big"),
            "bad.yaml:9: goal.radius: expected a number, got 'big'");
  EXPECT_EQ(baseError("radius: 0.5", "radius: \"0.5\""),
            "bad.yaml:9: goal.radius: expected a number, got the string \"0.5\"");
  EXPECT_EQ(baseError("radius: 0.5", "radius: true"),
            "bad.yaml:9: goal.radius: expected a number, got 'true'");
  EXPECT_EQ(baseError("radius: 0.5", "radius: [0.5]"),
            "bad.yaml:9: goal.radius: expected a number, got a list");
  EXPECT_EQ(baseError("radius: 0.5", "radius: 0x10"),
            "bad.yaml:9: goal.radius: expected a number, got '0x10'");
  EXPECT_EQ(baseError("start: [-3, 0]", "start: 3"),
            "bad.yaml:8: start: expected a list of numbers, got '3'");
  EXPECT_EQ(baseError("start: [-3, 0]", "start:"),
            "bad.yaml:8: start: expected a list of numbers, got an empty value");
  EXPECT_EQ(baseError("start: [-3, 0]", "start: [-3, [0]]"),
            "bad.yaml:8: start[1]: expected a number, got a list");
  EXPECT_EQ(baseError("start: [-3, 0]", "start: {x: -3}"),
            "bad.yaml:8: start: expected a list of numbers, got a mapping");
  EXPECT_EQ(baseError("goal: {center: [3, 0], radius: 0.5}", "goal: [3, 0]"),
            "bad.yaml:9: goal: expected a mapping, got a list");
  EXPECT_EQ(baseError("  B: [[0.0], [1.0]]", "  B: [0.0, 1.0]"),
            "bad.yaml:4: dynamics.B[0]: expected a list of numbers (a matrix row), got '0.0'");
  EXPECT_EQ(baseError("  A: [[0.0, 0.5], [-0.1, 0.2]]", "  A: 1"),
            "bad.yaml:3: dynamics.A: expected a list of rows (a matrix), got '1'");
  EXPECT_EQ(baseError("name: t", "name: [t]"), "bad.yaml:1: name: expected a string, got a list");
  EXPECT_EQ(baseError("name: t", "name:"),
            "bad.yaml:1: name: expected a string, got an empty value");
  EXPECT_EQ(loadError(appended("obstacles:\n  state_boxes: {lower: [1, 1], upper: [2, 2]}\n")),
            "bad.yaml:11: obstacles.state_boxes: expected a list of boxes, got a mapping");
  EXPECT_EQ(loadError(appended("planner: 5\n")),
            "bad.yaml:10: planner: expected a mapping, got '5'");
}

TEST(ProblemFileErrors, LinesInBlockStyle) {
  EXPECT_EQ(baseError("  A: [[0.0, 0.5], [-0.1, 0.2]]\n",
                      "  A:\n"
                      "    - [0.0, 0.5]\n"
                      "    - [-0.1, x]\n"),
            "bad.yaml:5: dynamics.A[1][1]: expected a number, got 'x'");
  EXPECT_EQ(baseError("start: [-3, 0]\n", "start:\n  - -3\n  - zero\n"),
            "bad.yaml:10: start[1]: expected a number, got 'zero'");
}

TEST(ProblemFileErrors, NonFinite) {
  EXPECT_EQ(baseError("[[0.0, 0.5]", "[[0.0, .nan]"),
            "bad.yaml:3: dynamics.A[0][1]: must be a finite number, got .nan");
  EXPECT_EQ(baseError("radius: 0.5", "radius: .inf"),
            "bad.yaml:9: goal.radius: must be a finite number, got .inf");
  EXPECT_EQ(baseError("start: [-3, 0]", "start: [-.Inf, 0]"),
            "bad.yaml:8: start[0]: must be a finite number, got -.Inf");
  EXPECT_EQ(baseError("upper: [0.5]", "upper: [nan]"),
            "bad.yaml:6: controls.box.upper[0]: must be a finite number, got nan");
  EXPECT_EQ(baseError("radius: 0.5", "radius: 1e999"),
            "bad.yaml:9: goal.radius: is out of the range of a double, got 1e999");
  EXPECT_EQ(loadError(appended("tie: {horizon: .NaN}\n")),
            "bad.yaml:10: tie.horizon: must be a finite number, got .NaN");
}

TEST(ProblemFileErrors, IntegerFields) {
  EXPECT_EQ(loadError(appended("planner: {min_steps: 1.5}\n")),
            "bad.yaml:10: planner.min_steps: must be an integer, got 1.5");
  EXPECT_EQ(loadError(appended("planner: {max_steps: 20.0}\n")),
            "bad.yaml:10: planner.max_steps: must be an integer, got 20.0");
  EXPECT_EQ(loadError(appended("tie: {n_s: ten}\n")),
            "bad.yaml:10: tie.n_s: expected an integer, got 'ten'");
  EXPECT_EQ(loadError(appended("tie: {directions: 1e1}\n")),
            "bad.yaml:10: tie.directions: must be an integer, got 1e1");
  EXPECT_EQ(loadError(appended("tie: {n_s: 99999999999}\n")),
            "bad.yaml:10: tie.n_s: is out of range for an integer, got 99999999999");
  EXPECT_EQ(loadError(appended("tie: {n_s: \"10\"}\n")),
            "bad.yaml:10: tie.n_s: expected an integer, got the string \"10\"");
  EXPECT_EQ(loadError(appended("tie: {n_s: .nan}\n")),
            "bad.yaml:10: tie.n_s: must be a finite number, got .nan");
  EXPECT_EQ(
      loadError(appended("obstacles:\n  workspace: {position: [0, 1.0], robot: {size: [1, 1]}}\n")),
      "bad.yaml:11: obstacles.workspace.position[1]: must be an integer, got 1.0");
  EXPECT_EQ(tie::parseProblem(appended("tie: {n_s: +7}\n"), "x").tie.n_s, 7);
}

// ---------------------------------------------------------------------------------------------
// Bad input: dimensions

TEST(ProblemFileErrors, ANotSquare) {
  EXPECT_EQ(baseError("[[0.0, 0.5], [-0.1, 0.2]]", "[[0.0, 0.5, 1.0], [-0.1, 0.2, 0.0]]"),
            "bad.yaml:3: dynamics.A: is 2 x 3; it must be square (n x n)");
}

TEST(ProblemFileErrors, RaggedRows) {
  EXPECT_EQ(baseError("[[0.0, 0.5], [-0.1, 0.2]]", "[[0.0, 0.5], [-0.1]]"),
            "bad.yaml:3: dynamics.A[1]: has 1 entry, expected 2 (the length of dynamics.A[0])");
  EXPECT_EQ(baseError("[[0.0], [1.0]]", "[[0.0], [1.0, 2.0]]"),
            "bad.yaml:4: dynamics.B[1]: has 2 entries, expected 1 (the length of dynamics.B[0])");
}

TEST(ProblemFileErrors, BRows) {
  EXPECT_EQ(
      baseError("[[0.0], [1.0]]", "[[0.0], [1.0], [2.0]]"),
      "bad.yaml:4: dynamics.B: has 3 rows, expected 2 (the state dimension, from dynamics.A)");
  EXPECT_EQ(baseError("[[0.0], [1.0]]", "[[1.0]]"),
            "bad.yaml:4: dynamics.B: has 1 row, expected 2 (the state dimension, from dynamics.A)");
  EXPECT_EQ(
      baseError("[[0.0], [1.0]]", "[]"),
      "bad.yaml:4: dynamics.B: has 0 rows, expected 2 (the state dimension, from dynamics.A)");
}

TEST(ProblemFileErrors, BNoColumns) {
  EXPECT_EQ(baseError("[[0.0], [1.0]]", "[[], []]"),
            "bad.yaml:4: dynamics.B: has no columns; at least one control input is needed");
}

TEST(ProblemFileErrors, DimensionTooSmall) {
  EXPECT_EQ(baseError("[[0.0, 0.5], [-0.1, 0.2]]", "[]"),
            "bad.yaml:3: dynamics.A: is empty; the state dimension must be at least 1");
  EXPECT_EQ(baseError("[[0.0, 0.5], [-0.1, 0.2]]", "[[]]"),
            "bad.yaml:3: dynamics.A: is 1 x 0; it must be square (n x n)");
}

TEST(ProblemFileErrors, DimensionTooLarge) {
  EXPECT_EQ(loadError(integrator(65, 1)),
            "bad.yaml:3: dynamics.A: state dimension 65 is above the maximum of 64");
  std::string wide = "[";  // (appends: GCC 12 warns falsely on "[" + std::string at -O3)
  wide += vectorText(65, 1);
  wide += ", ";
  wide += vectorText(65, 0);
  wide += "]";
  EXPECT_EQ(baseError("[[0.0], [1.0]]", wide),
            "bad.yaml:4: dynamics.B: control dimension 65 is above the maximum of 64");
}

TEST(ProblemFileErrors, VectorLengths) {
  EXPECT_EQ(baseError("  B: [[0.0], [1.0]]\n", "  B: [[0.0], [1.0]]\n  c: [0, 0, 0]\n"),
            "bad.yaml:5: dynamics.c: has 3 entries, expected 2 (the state dimension, from "
            "dynamics.A)");
  EXPECT_EQ(baseError("{lower: [-5, -3]", "{lower: [-5]"),
            "bad.yaml:7: state_bounds.lower: has 1 entry, expected 2 (the state dimension, from "
            "dynamics.A)");
  EXPECT_EQ(baseError("upper: [5, 3]", "upper: [5, 3, 1]"),
            "bad.yaml:7: state_bounds.upper: has 3 entries, expected 2 (the state dimension, from "
            "dynamics.A)");
  EXPECT_EQ(baseError("start: [-3, 0]", "start: [-3, 0, 0]"),
            "bad.yaml:8: start: has 3 entries, expected 2 (the state dimension, from dynamics.A)");
  EXPECT_EQ(baseError("center: [3, 0]", "center: [3]"),
            "bad.yaml:9: goal.center: has 1 entry, expected 2 (the state dimension, from "
            "dynamics.A)");
  EXPECT_EQ(baseError("lower: [-0.5]", "lower: [-0.5, 0]"),
            "bad.yaml:6: controls.box.lower: has 2 entries, expected 1 (the control dimension, "
            "from dynamics.B)");
  EXPECT_EQ(loadError(appended("obstacles:\n  state_boxes:\n    - {lower: [4], upper: [5, 3]}\n")),
            "bad.yaml:12: obstacles.state_boxes[0].lower: has 1 entry, expected 2 (the state "
            "dimension, from dynamics.A)");
}

// ---------------------------------------------------------------------------------------------
// Bad input: values

TEST(ProblemFileErrors, LowerNotBelowUpper) {
  EXPECT_EQ(
      baseError("{lower: [-5, -3]", "{lower: [-5, 3]"),
      "bad.yaml:7: state_bounds.lower[1]: must be less than state_bounds.upper[1] = 3, got 3");
  EXPECT_EQ(
      baseError("{lower: [-0.5], upper: [0.5]}", "{lower: [0.5], upper: [-0.5]}"),
      "bad.yaml:6: controls.box.lower[0]: must be less than controls.box.upper[0] = -0.5, got "
      "0.5");
  EXPECT_EQ(loadError(appended("obstacles:\n  state_boxes:\n"
                               "    - {lower: [4, 2], upper: [5, 3]}\n"
                               "    - {lower: [4, 2], upper: [5, 1.5]}\n")),
            "bad.yaml:13: obstacles.state_boxes[1].lower[1]: must be less than "
            "obstacles.state_boxes[1].upper[1] = 1.5, got 2");
}

TEST(ProblemFileErrors, ControlKinds) {
  EXPECT_EQ(baseError("  box: {lower: [-0.5], upper: [0.5]}\n",
                      "  box: {lower: [-0.5], upper: [0.5]}\n"
                      "  ellipsoid: {center: [0], shape: [[1]]}\n"),
            "bad.yaml:5: controls: give exactly one of 'box' or 'ellipsoid', not both");
  EXPECT_EQ(baseError("controls:\n  box: {lower: [-0.5], upper: [0.5]}\n", "controls: {}\n"),
            "bad.yaml:5: controls: missing 'box' or 'ellipsoid' (give exactly one)");
  EXPECT_EQ(
      baseError("  box: {lower: [-0.5], upper: [0.5]}\n", "  bx: {lower: [-0.5], upper: [0.5]}\n"),
      "bad.yaml:6: controls: unknown key 'bx' (did you mean 'box'?)");
}

namespace {
// kBase with two inputs and an ellipsoidal control set of the given shape.
std::string twoInputEllipsoid(const std::string& center, const std::string& shape) {
  return edit("  box: {lower: [-0.5], upper: [0.5]}",
              "  ellipsoid: {center: " + center + ", shape: " + shape + "}",
              edit("[[0.0], [1.0]]", "[[0.0, 0.0], [1.0, 0.5]]"));
}
}  // namespace

TEST(ProblemFileErrors, Ellipsoid) {
  EXPECT_NO_THROW(tie::parseProblem(twoInputEllipsoid("[0, 0]", "[[1, 0.5], [0.5, 1]]"), "x"));
  EXPECT_EQ(loadError(twoInputEllipsoid("[0, 0]", "[[1, 0.5], [0.2, 1]]")),
            "bad.yaml:6: controls.ellipsoid.shape: is not symmetric: shape[0][1] = 0.5 but "
            "shape[1][0] = 0.2");
  EXPECT_EQ(loadError(twoInputEllipsoid("[0, 0]", "[[1, 2], [2, 1]]")),
            "bad.yaml:6: controls.ellipsoid.shape: is not positive definite (its Cholesky "
            "factorisation fails)");
  EXPECT_EQ(loadError(twoInputEllipsoid("[0, 0]", "[[0, 0], [0, 1]]")),
            "bad.yaml:6: controls.ellipsoid.shape: is not positive definite (its Cholesky "
            "factorisation fails)");
  EXPECT_EQ(loadError(twoInputEllipsoid("[0, 0]", "[[1]]")),
            "bad.yaml:6: controls.ellipsoid.shape: is 1 x 1, expected 2 x 2 (the control "
            "dimension, from dynamics.B)");
  EXPECT_EQ(loadError(twoInputEllipsoid("[0]", "[[1, 0], [0, 1]]")),
            "bad.yaml:6: controls.ellipsoid.center: has 1 entry, expected 2 (the control "
            "dimension, from dynamics.B)");
  EXPECT_EQ(baseError("  box: {lower: [-0.5], upper: [0.5]}", "  ellipsoid: {shape: [[1]]}"),
            "bad.yaml:6: controls.ellipsoid: missing required key 'center'");
}

TEST(ProblemFileErrors, GoalRadius) {
  EXPECT_EQ(baseError("radius: 0.5", "radius: 0"),
            "bad.yaml:9: goal.radius: must be positive, got 0");
  EXPECT_EQ(baseError("radius: 0.5", "radius: -1"),
            "bad.yaml:9: goal.radius: must be positive, got -1");
}

TEST(ProblemFileErrors, GoalOutsideBounds) {
  EXPECT_EQ(baseError("center: [3, 0]", "center: [30, 0]"),
            "bad.yaml:9: goal: the goal ball (radius 0.5) lies entirely outside the state bounds");
  // A ball that only overlaps the bounds is fine.
  EXPECT_NO_THROW(tie::parseProblem(edit("center: [3, 0]", "center: [5.4, 0]"), "x"));
}

TEST(ProblemFileErrors, StartOutsideBounds) {
  EXPECT_EQ(baseError("start: [-3, 0]", "start: [6, 0]"),
            "bad.yaml:8: start[0]: 6 is outside the state bounds [-5, 5]");
  EXPECT_EQ(baseError("start: [-3, 0]", "start: [-3, -3.5]"),
            "bad.yaml:8: start[1]: -3.5 is outside the state bounds [-3, 3]");
  EXPECT_NO_THROW(tie::parseProblem(edit("start: [-3, 0]", "start: [-5, 3]"), "x"));  // closed
}

TEST(ProblemFileErrors, StartInObstacle) {
  EXPECT_EQ(loadError(appended("obstacles:\n  state_boxes:\n"
                               "    - {lower: [4, 2], upper: [5, 3]}\n"
                               "    - {lower: [-3, -1], upper: [-2, 1]}\n")),
            "bad.yaml:8: start: lies inside the state-space obstacle obstacles.state_boxes[1]");
}

TEST(ProblemFileErrors, Workspace) {
  const auto ws = [](const std::string& position, const std::string& extra) {
    return appended("obstacles:\n  workspace:\n    position: " + position +
                    "\n    robot: {size: [0.5, 0.1]}\n" + extra);
  };
  EXPECT_NO_THROW(tie::parseProblem(ws("[0, 1]", ""), "x"));
  EXPECT_EQ(
      loadError(ws("[0, 2]", "")),
      "bad.yaml:12: obstacles.workspace.position[1]: state index 2 is out of range (the state "
      "dimension is 2, so indices are 0 to 1)");
  EXPECT_EQ(loadError(ws("[-1, 1]", "")),
            "bad.yaml:12: obstacles.workspace.position[0]: state index -1 is out of range (the "
            "state dimension is 2, so indices are 0 to 1)");
  EXPECT_EQ(loadError(ws("[1, 1]", "")),
            "bad.yaml:12: obstacles.workspace.position: the two state indices must differ, got 1 "
            "twice");
  EXPECT_EQ(loadError(ws("[0, 1, 2]", "")),
            "bad.yaml:12: obstacles.workspace.position: has 3 entries, expected 2 (the state "
            "indices of the planar x and y)");
  EXPECT_EQ(loadError(ws("[0, 1]", "    heading: 2\n")),
            "bad.yaml:14: obstacles.workspace.heading: state index 2 is out of range (the state "
            "dimension is 2, so indices are 0 to 1)");
  EXPECT_EQ(loadError(ws("[0, 1]", "    heading: 1\n")),
            "bad.yaml:14: obstacles.workspace.heading: state index 1 is already a position index "
            "(obstacles.workspace.position)");
  EXPECT_EQ(loadError(edit("size: [0.5, 0.1]", "size: [0.5, 0]", ws("[0, 1]", ""))),
            "bad.yaml:13: obstacles.workspace.robot.size[1]: must be positive, got 0");
  EXPECT_EQ(loadError(edit("size: [0.5, 0.1]", "size: [0.5]", ws("[0, 1]", ""))),
            "bad.yaml:13: obstacles.workspace.robot.size: has 1 entry, expected 2 (width and "
            "height)");
  EXPECT_EQ(loadError(ws("[0, 1]",
                         "    boxes:\n      - {center: [0, 1], size: [1, 1]}\n"
                         "      - {center: [0, 1], size: [-1, 1]}\n")),
            "bad.yaml:16: obstacles.workspace.boxes[1].size[0]: must be positive, got -1");
  EXPECT_EQ(loadError(ws("[0, 1]", "    boxes:\n      - {center: [0, 1, 2], size: [1, 1]}\n")),
            "bad.yaml:15: obstacles.workspace.boxes[0].center: has 3 entries, expected 2 (x and "
            "y)");
  EXPECT_EQ(
      loadError(ws("[0, 1]", "    boxes:\n      - {center: [0, 1], size: [1, 1], angle: x}\n")),
      "bad.yaml:15: obstacles.workspace.boxes[0].angle: expected a number, got 'x'");
}

TEST(ProblemFileErrors, PlannerParameters) {
  EXPECT_EQ(loadError(appended("planner: {step: 0}\n")),
            "bad.yaml:10: planner.step: must be positive, got 0");
  EXPECT_EQ(loadError(appended("planner: {step: -0.05}\n")),
            "bad.yaml:10: planner.step: must be positive, got -0.05");
  EXPECT_EQ(loadError(appended("planner: {min_steps: 0}\n")),
            "bad.yaml:10: planner.min_steps: must be at least 1, got 0");
  EXPECT_EQ(loadError(appended("planner:\n  min_steps: 5\n  max_steps: 3\n")),
            "bad.yaml:12: planner.max_steps: must be at least planner.min_steps = 5, got 3");
  EXPECT_EQ(loadError(appended("planner: {min_steps: 25}\n")),  // max_steps defaults to 20
            "bad.yaml:10: planner.max_steps: must be at least planner.min_steps = 25, got 20");
  EXPECT_EQ(loadError(appended("planner: {selection_radius: 0}\n")),
            "bad.yaml:10: planner.selection_radius: must be positive, got 0");
  EXPECT_EQ(loadError(appended("planner: {pruning_radius: -0.1}\n")),
            "bad.yaml:10: planner.pruning_radius: must be positive, got -0.1");
  EXPECT_EQ(loadError(appended("planner: {goal_bias: 1.5}\n")),
            "bad.yaml:10: planner.goal_bias: must be in [0, 1], got 1.5");
  EXPECT_EQ(loadError(appended("planner: {goal_bias: -0.01}\n")),
            "bad.yaml:10: planner.goal_bias: must be in [0, 1], got -0.01");
}

TEST(ProblemFileErrors, TieParameters) {
  EXPECT_EQ(loadError(appended("tie: {delta: 0}\n")),
            "bad.yaml:10: tie.delta: must be positive, got 0");
  EXPECT_EQ(loadError(appended("tie: {delta: 0.5, horizon: 0.5}\n")),
            "bad.yaml:10: tie.horizon: must be greater than tie.delta = 0.5, got 0.5");
  EXPECT_EQ(loadError(appended("tie:\n  delta: 0.1\n  horizon: -3\n")),
            "bad.yaml:12: tie.horizon: must be greater than tie.delta = 0.1, got -3");
  EXPECT_EQ(loadError(appended("tie: {n_s: 0}\n")),
            "bad.yaml:10: tie.n_s: must be at least 1, got 0");
  EXPECT_EQ(loadError(appended("tie: {directions: -1}\n")),
            "bad.yaml:10: tie.directions: must be at least 0, got -1");
}

TEST(ProblemFileErrors, Name) {
  EXPECT_EQ(baseError("name: t", "name: \"\""), "bad.yaml:1: name: must not be empty");
  EXPECT_EQ(baseError("name: t", "name: \"a\\0b\""),
            "bad.yaml:1: name: contains the control character 0x00");
  EXPECT_EQ(baseError("name: t", "name: \"a\\nb\""),
            "bad.yaml:1: name: contains the control character 0x0a");
  EXPECT_EQ(tie::parseProblem(edit("name: t", "name: 2d"), "x").name, "2d");
}

TEST(ProblemFileErrors, ParseProblemNamesTheSource) {
  try {
    tie::parseProblem(edit("radius: 0.5", "radius: 0"), "in-memory");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "in-memory:9: goal.radius: must be positive, got 0");
  }
}

// ---------------------------------------------------------------------------------------------
// validateProblem: problems built in code (no line numbers)

namespace {
std::string validateError(const Problem& p) {
  try {
    tie::validateProblem(p);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error";
  return "";
}
}  // namespace

TEST(ValidateProblem, InCode) {
  Problem p = tie::parseProblem(kBase, "x");
  p.source = "";
  EXPECT_NO_THROW(tie::validateProblem(p));
  {
    Problem q = p;
    q.system.B = Eigen::MatrixXd::Zero(3, 1);
    EXPECT_EQ(validateError(q),
              "problem: dynamics.B: has 3 rows, expected 2 (the state dimension, from dynamics.A)");
  }
  {
    Problem q = p;
    q.system.A(1, 0) = std::nan("");
    EXPECT_EQ(validateError(q), "problem: dynamics.A[1][0]: must be a finite number, got nan");
  }
  {
    Problem q = p;
    q.system.c.resize(0);
    EXPECT_EQ(validateError(q),
              "problem: dynamics.c: has 0 entries, expected 2 (the state dimension, from "
              "dynamics.A)");
  }
  {
    Problem q = p;
    q.system.A = Eigen::MatrixXd::Zero(2, 3);
    EXPECT_EQ(validateError(q), "problem: dynamics.A: is 2 x 3; it must be square (n x n)");
  }
  {
    Problem q = p;
    q.obstacles.state_boxes.push_back({Eigen::Vector2d(-4, -1), Eigen::Vector2d(-2, 1)});
    EXPECT_EQ(validateError(q),
              "problem: start: lies inside the state-space obstacle obstacles.state_boxes[0]");
  }
  {
    Problem q = p;
    q.tie.horizon = 0.05;
    EXPECT_EQ(validateError(q),
              "problem: tie.horizon: must be greater than tie.delta = 0.1, got 0.05");
  }
  {
    Problem q = p;
    q.system.controls.kind = tie::ControlSet::Kind::ellipsoid;
    q.system.controls.center = Eigen::VectorXd::Zero(1);
    q.system.controls.shape = -Eigen::MatrixXd::Identity(1, 1);
    EXPECT_EQ(validateError(q),
              "problem: controls.ellipsoid.shape: is not positive definite (its Cholesky "
              "factorisation fails)");
  }
  {
    Problem q = p;
    q.source = "my.yaml";
    q.goal.radius = 0;
    EXPECT_EQ(validateError(q), "my.yaml: goal.radius: must be positive, got 0");
  }
  {
    Problem q = p;
    q.obstacles.workspace = tie::Workspace{};
    q.obstacles.workspace->robot_size = Eigen::Vector2d(1, 1);
    EXPECT_NO_THROW(tie::validateProblem(q));
    q.obstacles.workspace->heading = 7;
    EXPECT_EQ(validateError(q),
              "problem: obstacles.workspace.heading: state index 7 is out of range (the state "
              "dimension is 2, so indices are 0 to 1)");
  }
  {
    Problem q;  // nothing filled in
    EXPECT_EQ(validateError(q), "problem: name: must not be empty");
    q.name = "empty";
    EXPECT_EQ(validateError(q),
              "problem: dynamics.A: is empty; the state dimension must be at least 1");
  }
}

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
      const std::string mutant = edit(k, k.substr(0, k.find(':') + 2) + r, text);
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
    EXPECT_EQ(tryParse(edit("name: toy2d", "name: " + r, text)), Outcome::input_error) << r;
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
