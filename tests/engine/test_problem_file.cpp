// Problem files: every kind of bad input gets its exact one-line message (docs/problem-files.md;
// users script against these strings; the cases are the tables of problem_file_cases.hpp), what a
// valid file can say is read as written, and problems and configurations built in code get the
// same checks.
#include <gtest/gtest.h>

#include <cmath>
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
// What a valid file can say

TEST(ProblemFile, Defaults) {
  const auto [p, config] = tie::parseProblemFile(kBase, "base.yaml");
  EXPECT_EQ(p.source, "base.yaml");
  EXPECT_EQ(p.description, "");
  EXPECT_EQ(p.system.c, Eigen::Vector2d::Zero());
  EXPECT_TRUE(p.obstacles.state_boxes.empty());
  EXPECT_FALSE(p.obstacles.workspace.has_value());
  const tie::PlannerParams planner;
  EXPECT_EQ(config.planner.step, planner.step);
  EXPECT_EQ(config.planner.min_steps, planner.min_steps);
  EXPECT_EQ(config.planner.max_steps, planner.max_steps);
  EXPECT_EQ(config.planner.selection_radius, planner.selection_radius);
  EXPECT_EQ(config.planner.pruning_radius, planner.pruning_radius);
  EXPECT_EQ(config.planner.goal_bias, planner.goal_bias);
  EXPECT_EQ(config.tie.delta, 0.1);
  EXPECT_EQ(config.tie.n_s, 10);
  EXPECT_EQ(config.tie.horizon, 30.0);
  EXPECT_EQ(config.tie.directions, tie::kDefaultDirections);
}

TEST(ProblemFile, EveryOptionalField) {
  const auto [p, config] = tie::parseProblemFile(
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
  EXPECT_EQ(config.planner.step, 0.1);
  EXPECT_EQ(config.planner.min_steps, 2);
  EXPECT_EQ(config.planner.max_steps, 2);
  EXPECT_EQ(config.planner.selection_radius, 1.0);
  EXPECT_EQ(config.planner.pruning_radius, 0.5);
  EXPECT_EQ(config.planner.goal_bias, 1.0);
  EXPECT_EQ(config.tie.delta, 0.25);
  EXPECT_EQ(config.tie.n_s, 1);
  EXPECT_EQ(config.tie.horizon, 12.5);
  EXPECT_EQ(config.tie.directions, 0);
}

TEST(ProblemFile, EllipsoidControls) {
  const Problem p = tie::parseProblemFile(edit("  box: {lower: [-0.5], upper: [0.5]}",
                                               "  ellipsoid: {center: [0.1], shape: [[0.25]]}")
                                              .text(),
                                          "e.yaml")
                        .problem;
  EXPECT_EQ(p.system.controls.kind, tie::ControlSet::Kind::ellipsoid);
  EXPECT_EQ(p.system.controls.center, Eigen::VectorXd::Constant(1, 0.1));
  EXPECT_EQ(p.system.controls.shape, Eigen::MatrixXd::Constant(1, 1, 0.25));
}

TEST(ProblemFile, BlockStyleAndAnchors) {
  const Problem p = tie::parseProblemFile(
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
                        "block.yaml")
                        .problem;
  EXPECT_EQ(p.system.A(1, 0), -0.1);
  EXPECT_EQ(p.system.controls.lower[0], -0.5);
}

TEST(ProblemFile, Dimension64IsAllowed) {
  const Problem p = tie::parseProblemFile(integrator(64, 2), "big.yaml").problem;
  EXPECT_EQ(p.dimension(), 64);
  EXPECT_EQ(p.system.controlDimension(), 2);
}

TEST(ProblemFile, NameIsAnyScalar) {
  EXPECT_EQ(tie::parseProblemFile(edit("name: t", "name: 2d").text(), "x").problem.name, "2d");
}

TEST(ProblemFile, IntegerWithPlusSign) {
  EXPECT_EQ(tie::parseProblemFile(appended("tie: {n_s: +7}\n").text(), "x").config.tie.n_s, 7);
}

TEST(ProblemFile, Utf8WithByteOrderMark) {
  // UTF-8 text, with a byte-order mark, is fine.
  const Problem p =
      tie::parseProblemFile("\xef\xbb\xbf" + edit("name: t", "name: caf\xc3\xa9").text(), "u.yaml")
          .problem;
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
    tie::parseGeneratedProblemFile(GetParam().yaml.text(), "bad.yaml");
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
  const Problem p = tie::parseGeneratedProblemFile(kBase, "problem").problem;
  EXPECT_EQ(p.source, "");
  EXPECT_EQ(p.name, tie::parseProblemFile(kBase, "x").problem.name);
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
    tie::parseProblemFile(edit("radius: 0.5", "radius: 0").text(), "in-memory");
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
      tie::parseProblemFile(readText(dir + file), file);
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
  Problem p = tie::parseProblemFile(kBase, "x").problem;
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

// The configuration a file suggests is checked as its own part, with the file's field paths; one
// built in code gets the same messages from PlanConfig::validate, without a line.
TEST(ValidatePlanConfig, InCodeMessagesNameTheField) {
  const Problem p = tie::parseProblemFile(kBase, "x").problem;
  tie::PlanConfig c;
  EXPECT_NO_THROW(c.validate(p));
  c.tie.horizon = 0.05;
  try {
    c.validate(p);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "config: tie.horizon: must be greater than tie.delta = 0.1, got 0.05");
  }
  c = {};
  c.planner.min_steps = 0;
  try {
    c.validate(p);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "config: planner.min_steps: must be at least 1, got 0");
  }
}
