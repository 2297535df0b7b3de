#pragma once
// The bad problem files of tests/engine/test_problem_file.cpp and the exact one-line message each
// one gets (docs/problem-files.md, "The messages"), as tables: most are one edit of the small valid
// problem kBase, whose line numbers the messages refer to. Included by that test file only.
#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "tie/engine/problem.hpp"

namespace problem_file_cases {

// A small valid problem; the comments are the line numbers the messages below refer to.
inline const std::string kBase =
    "name: t\n"                                         // 1
    "dynamics:\n"                                       // 2
    "  A: [[0.0, 0.5], [-0.1, 0.2]]\n"                  // 3
    "  B: [[0.0], [1.0]]\n"                             // 4
    "controls:\n"                                       // 5
    "  box: {lower: [-0.5], upper: [0.5]}\n"            // 6
    "state_bounds: {lower: [-5, -3], upper: [5, 3]}\n"  // 7
    "start: [-3, 0]\n"                                  // 8
    "goal: {center: [3, 0], radius: 0.5}\n";            // 9

// The text of a problem file: a base text and edits applied to it in order. The edits are made
// when a test asks for text(), so that an edit that misses its target fails that test.
struct Yaml {
  std::string base;
  std::vector<std::pair<std::string, std::string>> edits;  // (from, to)

  // This text with the one occurrence of `from` replaced by `to`.
  Yaml edit(std::string from, std::string to) const {
    Yaml out = *this;
    out.edits.emplace_back(std::move(from), std::move(to));
    return out;
  }

  std::string text() const {
    std::string t = base;
    for (const auto& [from, to] : edits) {
      const auto pos = t.find(from);
      EXPECT_NE(pos, std::string::npos) << from;
      EXPECT_EQ(t.find(from, pos + 1), std::string::npos) << "ambiguous: " << from;
      if (pos != std::string::npos) t = t.substr(0, pos) + to + t.substr(pos + from.size());
    }
    return t;
  }
};

// Exactly `text`.
inline Yaml whole(std::string text) {
  return Yaml{std::move(text), {}};
}
// kBase with the one occurrence of `from` replaced by `to`.
inline Yaml edit(std::string from, std::string to) {
  return whole(kBase).edit(std::move(from), std::move(to));
}
// kBase plus lines 10, 11, ...
inline Yaml appended(const std::string& lines) {
  return whole(kBase + lines);
}

inline std::string vectorText(int n, double value) {
  std::string s = "[";
  for (int i = 0; i < n; ++i) s += (i ? ", " : "") + std::to_string(value);
  return s + "]";
}

// An n-dimensional single integrator with m inputs (m <= n): x_i' = u_i.
inline std::string integrator(int n, int m) {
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

// A B matrix of kBase's two rows with 65 columns.
inline std::string wideB() {
  std::string wide = "[";  // (appends: GCC 12 warns falsely on "[" + std::string at -O3)
  wide += vectorText(65, 1);
  wide += ", ";
  wide += vectorText(65, 0);
  wide += "]";
  return wide;
}

// kBase with two inputs and an ellipsoidal control set of the given shape.
inline Yaml twoInputEllipsoid(const std::string& center, const std::string& shape) {
  return edit("[[0.0], [1.0]]", "[[0.0, 0.0], [1.0, 0.5]]")
      .edit("  box: {lower: [-0.5], upper: [0.5]}",
            "  ellipsoid: {center: " + center + ", shape: " + shape + "}");
}

// kBase with a workspace at `position` (lines 10-13) and `extra` lines after it.
inline Yaml workspace(const std::string& position, const std::string& extra) {
  return appended("obstacles:\n  workspace:\n    position: " + position +
                  "\n    robot: {size: [0.5, 0.1]}\n" + extra);
}

// A file that must be refused with exactly `message` when loaded from "bad.yaml".
struct ErrorCase {
  const char* name;  // the test's name
  Yaml yaml;
  std::string message;
};

inline const std::string kEmptyFile =
    "bad.yaml: empty file (expected a mapping with the keys name, dynamics, controls, "
    "state_bounds, start and goal)";

// ---------------------------------------------------------------------------------------------
// The bytes: readable text, YAML, one document, a mapping.

inline const std::vector<ErrorCase> kByteErrors = {
    {"EmptyFile", whole(""), kEmptyFile},
    {"OnlyBlankLines", whole("\n\n   \n"), kEmptyFile},
    {"OnlyAComment", whole("# only a comment\n"), kEmptyFile},
    {"UnclosedFlowList", whole("name: t\ndynamics: [1, 2\nstart: 3\n"),
     "bad.yaml:3: not valid YAML: end of sequence flow not found (column 6)"},
    {"UnclosedQuote", whole("name: 't"),
     "bad.yaml:1: not valid YAML: illegal EOF in scalar (column 9)"},
    {"IllegalMapValue", whole("name: t\n a: b: c\n"),
     "bad.yaml:2: not valid YAML: illegal map value (column 3)"},
    {"IllegalFlowEnd", appended("start: [1, 2]]\n"),
     "bad.yaml:10: not valid YAML: illegal flow end (column 14)"},
    // yaml-cpp 0.7 alone would loop forever on these (YAML::LoadAll) or read an empty document.
    {"StrayCommaFirst", whole(",name: t\n"),
     "bad.yaml:1: not valid YAML: unexpected ',' (column 1)"},
    {"StrayCommaLineFirst", whole(",\n" + kBase),
     "bad.yaml:1: not valid YAML: unexpected ',' (column 1)"},
    {"StrayCommaIndented", whole("'t'\n  ,\n"),
     "bad.yaml:2: not valid YAML: unexpected ',' (column 3)"},
    {"StrayCommaLast", appended(",\n"),
     "bad.yaml:10: not valid YAML: end of map not found (column 1)"},
    {"BadIndentation", whole("  name: t\n dynamics: {}\n"),
     "bad.yaml:2: not valid YAML: text after the end of the top-level node (check the "
     "indentation)"},
    {"TwoDocuments", appended("---\nname: u\n"),
     "bad.yaml:10: holds 2 YAML documents, expected one"},
    {"ThreeDocuments", appended("---\n---\nname: u\n---\n"),
     "bad.yaml:10: holds 3 YAML documents, expected one"},
    {"NulByte", whole(std::string("name: t\ndynamics:\0\n", 19)),
     "bad.yaml:2: not a text file (it contains a NUL byte)"},
    {"PngHeader", whole("\x89PNG\r\n\x1a\n"),
     "bad.yaml:1: not a text file (it is not valid UTF-8)"},
    {"InvalidUtf8", whole("name: t\nname: \xc3\x28\n"),
     "bad.yaml:2: not a text file (it is not valid UTF-8)"},
    {"Utf16Surrogate", whole("name: \xed\xa0\x80\n"),
     "bad.yaml:1: not a text file (it is not valid UTF-8)"},
    {"OverlongSlash", whole("name: \xc0\xaf\n"),
     "bad.yaml:1: not a text file (it is not valid UTF-8)"},
    {"ControlCharacter", whole("name: t\x07\n"),
     "bad.yaml:1: not a text file (it contains the control character 0x07)"},
    // UTF-16 text has NUL bytes.
    {"Utf16Text", whole(std::string("n\0a\0m\0e\0", 8)),
     "bad.yaml:1: not a text file (it contains a NUL byte)"},
    {"TopLevelList", whole("- name\n- t\n"),
     "bad.yaml:1: expected a mapping at the top level, got a list"},
    {"TopLevelScalar", whole("toy2d\n"),
     "bad.yaml:1: expected a mapping at the top level, got 'toy2d'"},
    {"TopLevelEmpty", whole("~\n"),
     "bad.yaml:1: expected a mapping at the top level, got an empty value"},
};

// ---------------------------------------------------------------------------------------------
// Keys: required, known, unique, names.

inline const std::vector<ErrorCase> kKeyErrors = {
    {"MissingName", edit("name: t\n", ""), "bad.yaml:1: missing required key 'name'"},
    {"MissingDynamicsB", edit("  B: [[0.0], [1.0]]\n", ""),
     "bad.yaml:2: dynamics: missing required key 'B'"},
    {"MissingStart", edit("start: [-3, 0]\n", ""), "bad.yaml:1: missing required key 'start'"},
    {"MissingGoalRadius", edit(", radius: 0.5}", "}"),
     "bad.yaml:9: goal: missing required key 'radius'"},
    {"MissingStateBoundsUpper", edit("{lower: [-5, -3], upper: [5, 3]}", "{lower: [-5, -3]}"),
     "bad.yaml:7: state_bounds: missing required key 'upper'"},
    {"MissingWorkspaceRobot", appended("obstacles:\n  workspace:\n    position: [0, 1]\n"),
     "bad.yaml:11: obstacles.workspace: missing required key 'robot'"},
    {"UnknownHorizn", appended("tie:\n  horizn: 30\n"),
     "bad.yaml:11: tie: unknown key 'horizn' (did you mean 'horizon'?)"},
    {"UnknownDynamcs", edit("dynamics:", "dynamcs:"),
     "bad.yaml:2: unknown key 'dynamcs' (did you mean 'dynamics'?)"},
    {"UnknownCapitalStart", edit("start:", "Start:"),
     "bad.yaml:8: unknown key 'Start' (did you mean 'start'?)"},
    {"UnknownLowercaseB", edit("  B:", "  b:"),
     "bad.yaml:4: dynamics: unknown key 'b' (did you mean 'B'?)"},
    {"UnknownRaduis", edit("radius:", "raduis:"),
     "bad.yaml:9: goal: unknown key 'raduis' (did you mean 'radius'?)"},
    {"UnknownMinStep", appended("planner: {min_step: 2}\n"),
     "bad.yaml:10: planner: unknown key 'min_step' (did you mean 'min_steps'?)"},
    {"UnknownTopLevelKey", appended("colour: red\n"),
     "bad.yaml:10: unknown key 'colour' (expected one of: name, description, dynamics, "
     "controls, state_bounds, start, goal, obstacles, planner, tie)"},
    {"UnknownDynamicsKey", edit("  A:", "  D: [[1]]\n  A:"),
     "bad.yaml:3: dynamics: unknown key 'D' (expected one of: A, B, c)"},
    {"UnknownStateBoxUper",
     appended("obstacles:\n  state_boxes:\n    - {lower: [4, 2], uper: [5, 3]}\n"),
     "bad.yaml:12: obstacles.state_boxes[0]: unknown key 'uper' (did you mean 'upper'?)"},
    {"UnknownWorkspaceBoxAngel",
     appended("obstacles:\n  workspace:\n    position: [0, 1]\n"
              "    robot: {size: [1, 1]}\n    boxes:\n"
              "      - {center: [1, 1], size: [1, 1], angel: 1}\n"),
     "bad.yaml:15: obstacles.workspace.boxes[0]: unknown key 'angel' (did you mean 'angle'?)"},
    {"DuplicateStart", appended("start: [-3, 0]\n"),
     "bad.yaml:10: duplicate key 'start' (first given at line 8)"},
    {"DuplicateBoxLower", edit("upper: [0.5]", "lower: [1]"),
     "bad.yaml:6: controls.box: duplicate key 'lower' (first given at line 6)"},
    {"KeyIsAList", appended("? [a, b]\n: 1\n"),
     "bad.yaml:10: keys must be plain names, got a list"},
};

// ---------------------------------------------------------------------------------------------
// Types: numbers, integers, lists, matrices, mappings, strings.

inline const std::vector<ErrorCase> kTypeErrors = {
    {"RadiusWord", edit("radius: 0.5", "radius: big"),
     "bad.yaml:9: goal.radius: expected a number, got 'big'"},
    {"RadiusQuoted", edit("radius: 0.5", "radius: \"0.5\""),
     "bad.yaml:9: goal.radius: expected a number, got the string \"0.5\""},
    {"RadiusTrue", edit("radius: 0.5", "radius: true"),
     "bad.yaml:9: goal.radius: expected a number, got 'true'"},
    {"RadiusList", edit("radius: 0.5", "radius: [0.5]"),
     "bad.yaml:9: goal.radius: expected a number, got a list"},
    {"RadiusHex", edit("radius: 0.5", "radius: 0x10"),
     "bad.yaml:9: goal.radius: expected a number, got '0x10'"},
    {"StartScalar", edit("start: [-3, 0]", "start: 3"),
     "bad.yaml:8: start: expected a list of numbers, got '3'"},
    {"StartEmpty", edit("start: [-3, 0]", "start:"),
     "bad.yaml:8: start: expected a list of numbers, got an empty value"},
    {"StartNestedList", edit("start: [-3, 0]", "start: [-3, [0]]"),
     "bad.yaml:8: start[1]: expected a number, got a list"},
    {"StartMapping", edit("start: [-3, 0]", "start: {x: -3}"),
     "bad.yaml:8: start: expected a list of numbers, got a mapping"},
    {"GoalList", edit("goal: {center: [3, 0], radius: 0.5}", "goal: [3, 0]"),
     "bad.yaml:9: goal: expected a mapping, got a list"},
    {"MatrixRowScalar", edit("  B: [[0.0], [1.0]]", "  B: [0.0, 1.0]"),
     "bad.yaml:4: dynamics.B[0]: expected a list of numbers (a matrix row), got '0.0'"},
    {"MatrixScalar", edit("  A: [[0.0, 0.5], [-0.1, 0.2]]", "  A: 1"),
     "bad.yaml:3: dynamics.A: expected a list of rows (a matrix), got '1'"},
    {"NameList", edit("name: t", "name: [t]"), "bad.yaml:1: name: expected a string, got a list"},
    {"NameEmptyValue", edit("name: t", "name:"),
     "bad.yaml:1: name: expected a string, got an empty value"},
    {"StateBoxesMapping", appended("obstacles:\n  state_boxes: {lower: [1, 1], upper: [2, 2]}\n"),
     "bad.yaml:11: obstacles.state_boxes: expected a list of boxes, got a mapping"},
    {"PlannerScalar", appended("planner: 5\n"),
     "bad.yaml:10: planner: expected a mapping, got '5'"},
    {"BlockStyleMatrixEntry",
     edit("  A: [[0.0, 0.5], [-0.1, 0.2]]\n",
          "  A:\n"
          "    - [0.0, 0.5]\n"
          "    - [-0.1, x]\n"),
     "bad.yaml:5: dynamics.A[1][1]: expected a number, got 'x'"},
    {"BlockStyleListEntry", edit("start: [-3, 0]\n", "start:\n  - -3\n  - zero\n"),
     "bad.yaml:10: start[1]: expected a number, got 'zero'"},
    {"MatrixEntryNan", edit("[[0.0, 0.5]", "[[0.0, .nan]"),
     "bad.yaml:3: dynamics.A[0][1]: must be a finite number, got .nan"},
    {"RadiusInf", edit("radius: 0.5", "radius: .inf"),
     "bad.yaml:9: goal.radius: must be a finite number, got .inf"},
    {"StartMinusInf", edit("start: [-3, 0]", "start: [-.Inf, 0]"),
     "bad.yaml:8: start[0]: must be a finite number, got -.Inf"},
    {"BoxUpperNan", edit("upper: [0.5]", "upper: [nan]"),
     "bad.yaml:6: controls.box.upper[0]: must be a finite number, got nan"},
    {"RadiusAboveDoubleRange", edit("radius: 0.5", "radius: 1e999"),
     "bad.yaml:9: goal.radius: is out of the range of a double, got 1e999"},
    {"HorizonNaN", appended("tie: {horizon: .NaN}\n"),
     "bad.yaml:10: tie.horizon: must be a finite number, got .NaN"},
    {"MinStepsFraction", appended("planner: {min_steps: 1.5}\n"),
     "bad.yaml:10: planner.min_steps: must be an integer, got 1.5"},
    {"MaxStepsPointZero", appended("planner: {max_steps: 20.0}\n"),
     "bad.yaml:10: planner.max_steps: must be an integer, got 20.0"},
    {"NsWord", appended("tie: {n_s: ten}\n"),
     "bad.yaml:10: tie.n_s: expected an integer, got 'ten'"},
    {"DirectionsExponent", appended("tie: {directions: 1e1}\n"),
     "bad.yaml:10: tie.directions: must be an integer, got 1e1"},
    {"NsAboveIntRange", appended("tie: {n_s: 99999999999}\n"),
     "bad.yaml:10: tie.n_s: is out of range for an integer, got 99999999999"},
    {"NsQuoted", appended("tie: {n_s: \"10\"}\n"),
     "bad.yaml:10: tie.n_s: expected an integer, got the string \"10\""},
    {"NsNan", appended("tie: {n_s: .nan}\n"),
     "bad.yaml:10: tie.n_s: must be a finite number, got .nan"},
    {"PositionFraction",
     appended("obstacles:\n  workspace: {position: [0, 1.0], robot: {size: [1, 1]}}\n"),
     "bad.yaml:11: obstacles.workspace.position[1]: must be an integer, got 1.0"},
};

// ---------------------------------------------------------------------------------------------
// Dimensions: A square, B's rows and columns, vector lengths.

inline const std::vector<ErrorCase> kDimensionErrors = {
    {"ANotSquare", edit("[[0.0, 0.5], [-0.1, 0.2]]", "[[0.0, 0.5, 1.0], [-0.1, 0.2, 0.0]]"),
     "bad.yaml:3: dynamics.A: is 2 x 3; it must be square (n x n)"},
    {"RaggedA", edit("[[0.0, 0.5], [-0.1, 0.2]]", "[[0.0, 0.5], [-0.1]]"),
     "bad.yaml:3: dynamics.A[1]: has 1 entry, expected 2 (the length of dynamics.A[0])"},
    {"RaggedB", edit("[[0.0], [1.0]]", "[[0.0], [1.0, 2.0]]"),
     "bad.yaml:4: dynamics.B[1]: has 2 entries, expected 1 (the length of dynamics.B[0])"},
    {"BThreeRows", edit("[[0.0], [1.0]]", "[[0.0], [1.0], [2.0]]"),
     "bad.yaml:4: dynamics.B: has 3 rows, expected 2 (the state dimension, from dynamics.A)"},
    {"BOneRow", edit("[[0.0], [1.0]]", "[[1.0]]"),
     "bad.yaml:4: dynamics.B: has 1 row, expected 2 (the state dimension, from dynamics.A)"},
    {"BNoRows", edit("[[0.0], [1.0]]", "[]"),
     "bad.yaml:4: dynamics.B: has 0 rows, expected 2 (the state dimension, from dynamics.A)"},
    {"BNoColumns", edit("[[0.0], [1.0]]", "[[], []]"),
     "bad.yaml:4: dynamics.B: has no columns; at least one control input is needed"},
    {"AEmpty", edit("[[0.0, 0.5], [-0.1, 0.2]]", "[]"),
     "bad.yaml:3: dynamics.A: is empty; the state dimension must be at least 1"},
    {"AOneByZero", edit("[[0.0, 0.5], [-0.1, 0.2]]", "[[]]"),
     "bad.yaml:3: dynamics.A: is 1 x 0; it must be square (n x n)"},
    {"StateDimension65", whole(integrator(65, 1)),
     "bad.yaml:3: dynamics.A: state dimension 65 is above the maximum of 64"},
    {"ControlDimension65", edit("[[0.0], [1.0]]", wideB()),
     "bad.yaml:4: dynamics.B: control dimension 65 is above the maximum of 64"},
    {"CLength", edit("  B: [[0.0], [1.0]]\n", "  B: [[0.0], [1.0]]\n  c: [0, 0, 0]\n"),
     "bad.yaml:5: dynamics.c: has 3 entries, expected 2 (the state dimension, from "
     "dynamics.A)"},
    {"StateBoundsLowerLength", edit("{lower: [-5, -3]", "{lower: [-5]"),
     "bad.yaml:7: state_bounds.lower: has 1 entry, expected 2 (the state dimension, from "
     "dynamics.A)"},
    {"StateBoundsUpperLength", edit("upper: [5, 3]", "upper: [5, 3, 1]"),
     "bad.yaml:7: state_bounds.upper: has 3 entries, expected 2 (the state dimension, from "
     "dynamics.A)"},
    {"StartLength", edit("start: [-3, 0]", "start: [-3, 0, 0]"),
     "bad.yaml:8: start: has 3 entries, expected 2 (the state dimension, from dynamics.A)"},
    {"GoalCenterLength", edit("center: [3, 0]", "center: [3]"),
     "bad.yaml:9: goal.center: has 1 entry, expected 2 (the state dimension, from "
     "dynamics.A)"},
    {"ControlBoxLowerLength", edit("lower: [-0.5]", "lower: [-0.5, 0]"),
     "bad.yaml:6: controls.box.lower: has 2 entries, expected 1 (the control dimension, "
     "from dynamics.B)"},
    {"StateBoxLowerLength",
     appended("obstacles:\n  state_boxes:\n    - {lower: [4], upper: [5, 3]}\n"),
     "bad.yaml:12: obstacles.state_boxes[0].lower: has 1 entry, expected 2 (the state "
     "dimension, from dynamics.A)"},
};

// ---------------------------------------------------------------------------------------------
// Values: boxes, control sets, goal, start, workspace, parameters, name.

inline const std::vector<ErrorCase> kValueErrors = {
    {"StateBoundsLowerEqualsUpper", edit("{lower: [-5, -3]", "{lower: [-5, 3]"),
     "bad.yaml:7: state_bounds.lower[1]: must be less than state_bounds.upper[1] = 3, got 3"},
    {"ControlBoxReversed", edit("{lower: [-0.5], upper: [0.5]}", "{lower: [0.5], upper: [-0.5]}"),
     "bad.yaml:6: controls.box.lower[0]: must be less than controls.box.upper[0] = -0.5, got "
     "0.5"},
    {"StateBoxReversed",
     appended("obstacles:\n  state_boxes:\n"
              "    - {lower: [4, 2], upper: [5, 3]}\n"
              "    - {lower: [4, 2], upper: [5, 1.5]}\n"),
     "bad.yaml:13: obstacles.state_boxes[1].lower[1]: must be less than "
     "obstacles.state_boxes[1].upper[1] = 1.5, got 2"},
    {"BoxAndEllipsoid",
     edit("  box: {lower: [-0.5], upper: [0.5]}\n",
          "  box: {lower: [-0.5], upper: [0.5]}\n"
          "  ellipsoid: {center: [0], shape: [[1]]}\n"),
     "bad.yaml:5: controls: give exactly one of 'box' or 'ellipsoid', not both"},
    {"NeitherBoxNorEllipsoid",
     edit("controls:\n  box: {lower: [-0.5], upper: [0.5]}\n", "controls: {}\n"),
     "bad.yaml:5: controls: missing 'box' or 'ellipsoid' (give exactly one)"},
    {"ControlKindTypo",
     edit("  box: {lower: [-0.5], upper: [0.5]}\n", "  bx: {lower: [-0.5], upper: [0.5]}\n"),
     "bad.yaml:6: controls: unknown key 'bx' (did you mean 'box'?)"},
    {"EllipsoidNotSymmetric", twoInputEllipsoid("[0, 0]", "[[1, 0.5], [0.2, 1]]"),
     "bad.yaml:6: controls.ellipsoid.shape: is not symmetric: shape[0][1] = 0.5 but "
     "shape[1][0] = 0.2"},
    {"EllipsoidIndefinite", twoInputEllipsoid("[0, 0]", "[[1, 2], [2, 1]]"),
     "bad.yaml:6: controls.ellipsoid.shape: is not positive definite (its Cholesky "
     "factorisation fails)"},
    {"EllipsoidSingular", twoInputEllipsoid("[0, 0]", "[[0, 0], [0, 1]]"),
     "bad.yaml:6: controls.ellipsoid.shape: is not positive definite (its Cholesky "
     "factorisation fails)"},
    {"EllipsoidShapeSize", twoInputEllipsoid("[0, 0]", "[[1]]"),
     "bad.yaml:6: controls.ellipsoid.shape: is 1 x 1, expected 2 x 2 (the control "
     "dimension, from dynamics.B)"},
    {"EllipsoidCenterLength", twoInputEllipsoid("[0]", "[[1, 0], [0, 1]]"),
     "bad.yaml:6: controls.ellipsoid.center: has 1 entry, expected 2 (the control "
     "dimension, from dynamics.B)"},
    {"EllipsoidMissingCenter",
     edit("  box: {lower: [-0.5], upper: [0.5]}", "  ellipsoid: {shape: [[1]]}"),
     "bad.yaml:6: controls.ellipsoid: missing required key 'center'"},
    {"GoalRadiusZero", edit("radius: 0.5", "radius: 0"),
     "bad.yaml:9: goal.radius: must be positive, got 0"},
    {"GoalRadiusNegative", edit("radius: 0.5", "radius: -1"),
     "bad.yaml:9: goal.radius: must be positive, got -1"},
    {"GoalOutsideBounds", edit("center: [3, 0]", "center: [30, 0]"),
     "bad.yaml:9: goal: the goal ball (radius 0.5) lies entirely outside the state bounds"},
    {"GoalIndicesOutOfRange", edit("radius: 0.5}", "radius: 0.5, indices: [2]}"),
     "bad.yaml:9: goal.indices[0]: state index 2 is out of range (the state dimension is 2, so "
     "indices are 0 to 1)"},
    {"GoalIndicesNotIncreasing",
     edit("center: [3, 0], radius: 0.5}", "center: [3, 0], radius: 0.5, indices: [1, 0]}"),
     "bad.yaml:9: goal.indices[1]: 0 does not follow 1 (list the goal's coordinates once each, in "
     "increasing order)"},
    {"GoalIndicesRepeated",
     edit("center: [3, 0], radius: 0.5}", "center: [3, 0], radius: 0.5, indices: [0, 0]}"),
     "bad.yaml:9: goal.indices[1]: 0 does not follow 0 (list the goal's coordinates once each, in "
     "increasing order)"},
    {"GoalIndicesEmpty", edit("radius: 0.5}", "radius: 0.5, indices: []}"),
     "bad.yaml:9: goal.indices: is empty (list the goal's coordinates, or leave indices out for "
     "all of them)"},
    {"GoalIndicesCenterLength", edit("radius: 0.5}", "radius: 0.5, indices: [0]}"),
     "bad.yaml:9: goal.center: has 2 entries, expected 1 (one per coordinate of goal.indices)"},
    {"GoalOnSomeCoordinatesOutsideBounds",
     edit("center: [3, 0], radius: 0.5}", "center: [30], radius: 0.5, indices: [0]}"),
     "bad.yaml:9: goal: the goal ball (radius 0.5) lies entirely outside the state bounds"},
    {"StartAboveBounds", edit("start: [-3, 0]", "start: [6, 0]"),
     "bad.yaml:8: start[0]: 6 is outside the state bounds [-5, 5]"},
    {"StartBelowBounds", edit("start: [-3, 0]", "start: [-3, -3.5]"),
     "bad.yaml:8: start[1]: -3.5 is outside the state bounds [-3, 3]"},
    {"StartInObstacle",
     appended("obstacles:\n  state_boxes:\n"
              "    - {lower: [4, 2], upper: [5, 3]}\n"
              "    - {lower: [-3, -1], upper: [-2, 1]}\n"),
     "bad.yaml:8: start: lies inside the state-space obstacle obstacles.state_boxes[1]"},
    {"PositionAboveDimension", workspace("[0, 2]", ""),
     "bad.yaml:12: obstacles.workspace.position[1]: state index 2 is out of range (the state "
     "dimension is 2, so indices are 0 to 1)"},
    {"PositionNegative", workspace("[-1, 1]", ""),
     "bad.yaml:12: obstacles.workspace.position[0]: state index -1 is out of range (the "
     "state dimension is 2, so indices are 0 to 1)"},
    {"PositionTwice", workspace("[1, 1]", ""),
     "bad.yaml:12: obstacles.workspace.position: the two state indices must differ, got 1 "
     "twice"},
    {"PositionThreeIndices", workspace("[0, 1, 2]", ""),
     "bad.yaml:12: obstacles.workspace.position: has 3 entries, expected 2 (the state "
     "indices of the planar x and y)"},
    {"HeadingAboveDimension", workspace("[0, 1]", "    heading: 2\n"),
     "bad.yaml:14: obstacles.workspace.heading: state index 2 is out of range (the state "
     "dimension is 2, so indices are 0 to 1)"},
    {"HeadingIsPosition", workspace("[0, 1]", "    heading: 1\n"),
     "bad.yaml:14: obstacles.workspace.heading: state index 1 is already a position index "
     "(obstacles.workspace.position)"},
    {"RobotSizeZero", workspace("[0, 1]", "").edit("size: [0.5, 0.1]", "size: [0.5, 0]"),
     "bad.yaml:13: obstacles.workspace.robot.size[1]: must be positive, got 0"},
    {"RobotSizeLength", workspace("[0, 1]", "").edit("size: [0.5, 0.1]", "size: [0.5]"),
     "bad.yaml:13: obstacles.workspace.robot.size: has 1 entry, expected 2 (width and "
     "height)"},
    {"WorkspaceBoxSizeNegative",
     workspace("[0, 1]",
               "    boxes:\n      - {center: [0, 1], size: [1, 1]}\n"
               "      - {center: [0, 1], size: [-1, 1]}\n"),
     "bad.yaml:16: obstacles.workspace.boxes[1].size[0]: must be positive, got -1"},
    {"WorkspaceBoxCenterLength",
     workspace("[0, 1]", "    boxes:\n      - {center: [0, 1, 2], size: [1, 1]}\n"),
     "bad.yaml:15: obstacles.workspace.boxes[0].center: has 3 entries, expected 2 (x and "
     "y)"},
    {"WorkspaceBoxAngleWord",
     workspace("[0, 1]", "    boxes:\n      - {center: [0, 1], size: [1, 1], angle: x}\n"),
     "bad.yaml:15: obstacles.workspace.boxes[0].angle: expected a number, got 'x'"},
    {"StepZero", appended("planner: {step: 0}\n"),
     "bad.yaml:10: planner.step: must be positive, got 0"},
    {"StepNegative", appended("planner: {step: -0.05}\n"),
     "bad.yaml:10: planner.step: must be positive, got -0.05"},
    {"MinStepsZero", appended("planner: {min_steps: 0}\n"),
     "bad.yaml:10: planner.min_steps: must be at least 1, got 0"},
    {"MaxStepsBelowMinSteps", appended("planner:\n  min_steps: 5\n  max_steps: 3\n"),
     "bad.yaml:12: planner.max_steps: must be at least planner.min_steps = 5, got 3"},
    // max_steps defaults to 20.
    {"MinStepsAboveDefaultMaxSteps", appended("planner: {min_steps: 25}\n"),
     "bad.yaml:10: planner.max_steps: must be at least planner.min_steps = 25, got 20"},
    {"SelectionRadiusZero", appended("planner: {selection_radius: 0}\n"),
     "bad.yaml:10: planner.selection_radius: must be positive, got 0"},
    {"PruningRadiusNegative", appended("planner: {pruning_radius: -0.1}\n"),
     "bad.yaml:10: planner.pruning_radius: must be positive, got -0.1"},
    {"GoalBiasAboveOne", appended("planner: {goal_bias: 1.5}\n"),
     "bad.yaml:10: planner.goal_bias: must be in [0, 1], got 1.5"},
    {"GoalBiasNegative", appended("planner: {goal_bias: -0.01}\n"),
     "bad.yaml:10: planner.goal_bias: must be in [0, 1], got -0.01"},
    {"DeltaZero", appended("tie: {delta: 0}\n"), "bad.yaml:10: tie.delta: must be positive, got 0"},
    {"HorizonEqualsDelta", appended("tie: {delta: 0.5, horizon: 0.5}\n"),
     "bad.yaml:10: tie.horizon: must be greater than tie.delta = 0.5, got 0.5"},
    {"HorizonNegative", appended("tie:\n  delta: 0.1\n  horizon: -3\n"),
     "bad.yaml:12: tie.horizon: must be greater than tie.delta = 0.1, got -3"},
    {"NsZero", appended("tie: {n_s: 0}\n"), "bad.yaml:10: tie.n_s: must be at least 1, got 0"},
    {"DirectionsNegative", appended("tie: {directions: -1}\n"),
     "bad.yaml:10: tie.directions: must be at least 0, got -1"},
    {"NameEmpty", edit("name: t", "name: \"\""), "bad.yaml:1: name: must not be empty"},
    {"NameNul", edit("name: t", "name: \"a\\0b\""),
     "bad.yaml:1: name: contains the control character 0x00"},
    {"NameNewline", edit("name: t", "name: \"a\\nb\""),
     "bad.yaml:1: name: contains the control character 0x0a"},
};

// ---------------------------------------------------------------------------------------------
// Valid edge cases: files that must load.

struct AcceptedCase {
  const char* name;
  Yaml yaml;
};

inline const std::vector<AcceptedCase> kAcceptedFiles = {
    // A trailing document marker alone is harmless.
    {"TrailingDocumentMarker", appended("---\n")},
    {"SymmetricEllipsoid", twoInputEllipsoid("[0, 0]", "[[1, 0.5], [0.5, 1]]")},
    // A goal ball that only overlaps the bounds is fine.
    {"GoalOverlapsBounds", edit("center: [3, 0]", "center: [5.4, 0]")},
    // The state bounds are closed.
    {"StartOnBoundsCorner", edit("start: [-3, 0]", "start: [-5, 3]")},
    {"WorkspaceWithoutBoxes", workspace("[0, 1]", "")},
};

// ---------------------------------------------------------------------------------------------
// validateProblem on problems built in code: kBase as loaded (source ""), then `change`d.

struct InCodeCase {
  const char* name;
  void (*change)(tie::Problem&);
  const char* message;
};

inline const std::vector<InCodeCase> kInCodeErrors = {
    {"BRows", [](tie::Problem& q) { q.system.B = Eigen::MatrixXd::Zero(3, 1); },
     "problem: dynamics.B: has 3 rows, expected 2 (the state dimension, from dynamics.A)"},
    {"ANan", [](tie::Problem& q) { q.system.A(1, 0) = std::nan(""); },
     "problem: dynamics.A[1][0]: must be a finite number, got nan"},
    {"CEmpty", [](tie::Problem& q) { q.system.c.resize(0); },
     "problem: dynamics.c: has 0 entries, expected 2 (the state dimension, from "
     "dynamics.A)"},
    {"ANotSquare", [](tie::Problem& q) { q.system.A = Eigen::MatrixXd::Zero(2, 3); },
     "problem: dynamics.A: is 2 x 3; it must be square (n x n)"},
    {"StartInStateBox",
     [](tie::Problem& q) {
       q.obstacles.state_boxes.push_back({Eigen::Vector2d(-4, -1), Eigen::Vector2d(-2, 1)});
     },
     "problem: start: lies inside the state-space obstacle obstacles.state_boxes[0]"},
    {"EllipsoidNotPositiveDefinite",
     [](tie::Problem& q) {
       q.system.controls.kind = tie::ControlSet::Kind::ellipsoid;
       q.system.controls.center = Eigen::VectorXd::Zero(1);
       q.system.controls.shape = -Eigen::MatrixXd::Identity(1, 1);
     },
     "problem: controls.ellipsoid.shape: is not positive definite (its Cholesky "
     "factorisation fails)"},
    {"SourceNamesTheProblem",
     [](tie::Problem& q) {
       q.source = "my.yaml";
       q.goal.radius = 0;
     },
     "my.yaml: goal.radius: must be positive, got 0"},
    {"HeadingOutOfRange",
     [](tie::Problem& q) {
       q.obstacles.workspace = tie::Workspace{};
       q.obstacles.workspace->robot_size = Eigen::Vector2d(1, 1);
       q.obstacles.workspace->heading = 7;
     },
     "problem: obstacles.workspace.heading: state index 7 is out of range (the state "
     "dimension is 2, so indices are 0 to 1)"},
    {"NothingFilledIn", [](tie::Problem& q) { q = tie::Problem{}; },
     "problem: name: must not be empty"},
    {"OnlyAName",
     [](tie::Problem& q) {
       q = tie::Problem{};
       q.name = "empty";
     },
     "problem: dynamics.A: is empty; the state dimension must be at least 1"},
};

// gtest prints a failing case by its name, not by its bytes.
inline void PrintTo(const ErrorCase& c, std::ostream* os) {
  *os << c.name;
}
inline void PrintTo(const AcceptedCase& c, std::ostream* os) {
  *os << c.name;
}
inline void PrintTo(const InCodeCase& c, std::ostream* os) {
  *os << c.name;
}

}  // namespace problem_file_cases
