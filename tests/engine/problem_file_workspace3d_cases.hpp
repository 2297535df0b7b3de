#pragma once
// The spatial workspace (obstacles.workspace3d) in the tables of
// tests/engine/test_problem_file.cpp: bad files with their exact one-line messages
// (docs/problem-files.md, "The messages"), files that must load, and problems built in code. Most
// are one edit of a 6-D single integrator with a spatial workspace, whose line numbers the messages
// refer to.
#include <string>
#include <vector>

#include "problem_file_cases.hpp"

namespace problem_file_cases {

// A 6-D single integrator with 3 inputs (lines 1-9), then a spatial workspace at `position`
// (lines 10-13) and `extra` lines after it.
inline Yaml workspace3d(const std::string& position, const std::string& extra) {
  return whole(integrator(6, 3) + "obstacles:\n  workspace3d:\n    position: " + position +
               "\n    robot: {size: [0.5, 0.4, 0.1]}\n" + extra);
}
// The same with the orientation {roll, pitch, yaw} on line 14.
inline Yaml oriented3d(const std::string& orientation) {
  return workspace3d("[0, 1, 2]", "    orientation: " + orientation + "\n");
}
// The same with one obstacle box on line 15 (line 14: "boxes:").
inline Yaml box3d(const std::string& box) {
  return workspace3d("[0, 1, 2]", "    boxes:\n      - " + box + "\n");
}

inline const std::string kOutOfRange6 =
    "is out of range (the state dimension is 6, so indices "
    "are 0 to 5)";

inline const std::vector<ErrorCase> kWorkspace3dErrors = {
    // Keys
    {"MissingRobot3d",
     whole(integrator(6, 3) + "obstacles:\n  workspace3d:\n    position: [0, 1, 2]\n"),
     "bad.yaml:11: obstacles.workspace3d: missing required key 'robot'"},
    {"MissingPosition3d",
     whole(integrator(6, 3) + "obstacles:\n  workspace3d:\n    robot: {size: [1, 1, 1]}\n"),
     "bad.yaml:11: obstacles.workspace3d: missing required key 'position'"},
    {"MissingBoxSize3d", box3d("{center: [1, 1, 1]}"),
     "bad.yaml:15: obstacles.workspace3d.boxes[0]: missing required key 'size'"},
    {"UnknownOrientaton", workspace3d("[0, 1, 2]", "    orientaton: {yaw: 3}\n"),
     "bad.yaml:14: obstacles.workspace3d: unknown key 'orientaton' (did you mean "
     "'orientation'?)"},
    {"UnknownRol", oriented3d("{rol: 3}"),
     "bad.yaml:14: obstacles.workspace3d.orientation: unknown key 'rol' (did you mean 'roll'?)"},
    {"UnknownHeadingIn3d", workspace3d("[0, 1, 2]", "    heading: 3\n"),
     "bad.yaml:14: obstacles.workspace3d: unknown key 'heading' (expected one of: position, "
     "orientation, robot, boxes)"},
    {"UnknownBoxAngle3d", box3d("{center: [1, 1, 1], size: [1, 1, 1], angle: 1}"),
     "bad.yaml:15: obstacles.workspace3d.boxes[0]: unknown key 'angle' (expected one of: "
     "center, size, rpy)"},
    {"UnknownObstaclesWorkspace4d", whole(integrator(6, 3) + "obstacles:\n  workspace4d: {}\n"),
     "bad.yaml:11: obstacles: unknown key 'workspace4d' (did you mean 'workspace3d'?)"},
    // Types
    {"PositionFraction3d", workspace3d("[0, 1, 2.0]", ""),
     "bad.yaml:12: obstacles.workspace3d.position[2]: must be an integer, got 2.0"},
    {"PositionScalar3d", workspace3d("2", ""),
     "bad.yaml:12: obstacles.workspace3d.position: expected a list of 3 state indices, got '2'"},
    {"OrientationList", oriented3d("[3, 4, 5]"),
     "bad.yaml:14: obstacles.workspace3d.orientation: expected a mapping, got a list"},
    {"YawWord", oriented3d("{yaw: psi}"),
     "bad.yaml:14: obstacles.workspace3d.orientation.yaw: expected an integer, got 'psi'"},
    {"BoxRpyWord", box3d("{center: [1, 1, 1], size: [1, 1, 1], rpy: flat}"),
     "bad.yaml:15: obstacles.workspace3d.boxes[0].rpy: expected a list of numbers, got 'flat'"},
    {"BoxCenterNan3d", box3d("{center: [1, .nan, 1], size: [1, 1, 1]}"),
     "bad.yaml:15: obstacles.workspace3d.boxes[0].center[1]: must be a finite number, got .nan"},
    // Lengths
    {"PositionTwoIndices3d", workspace3d("[0, 1]", ""),
     "bad.yaml:12: obstacles.workspace3d.position: has 2 entries, expected 3 (the state indices "
     "of x, y and z)"},
    {"RobotSizeLength3d", workspace3d("[0, 1, 2]", "").edit("[0.5, 0.4, 0.1]", "[0.5, 0.4]"),
     "bad.yaml:13: obstacles.workspace3d.robot.size: has 2 entries, expected 3 (length, width "
     "and height)"},
    {"BoxCenterLength3d", box3d("{center: [1, 1], size: [1, 1, 1]}"),
     "bad.yaml:15: obstacles.workspace3d.boxes[0].center: has 2 entries, expected 3 (x, y and "
     "z)"},
    {"BoxSizeLength3d", box3d("{center: [1, 1, 1], size: [1, 1, 1, 1]}"),
     "bad.yaml:15: obstacles.workspace3d.boxes[0].size: has 4 entries, expected 3 (length, "
     "width and height)"},
    {"BoxRpyLength", box3d("{center: [1, 1, 1], size: [1, 1, 1], rpy: [0, 1]}"),
     "bad.yaml:15: obstacles.workspace3d.boxes[0].rpy: has 2 entries, expected 3 (roll, pitch "
     "and yaw)"},
    // Values
    {"PositionAboveDimension3d", workspace3d("[0, 1, 6]", ""),
     "bad.yaml:12: obstacles.workspace3d.position[2]: state index 6 " + kOutOfRange6},
    {"PositionNegative3d", workspace3d("[0, -1, 2]", ""),
     "bad.yaml:12: obstacles.workspace3d.position[1]: state index -1 " + kOutOfRange6},
    {"PositionTwice3d", workspace3d("[2, 1, 2]", ""),
     "bad.yaml:12: obstacles.workspace3d.position: the three state indices must differ, got 2 "
     "twice"},
    {"RollAboveDimension", oriented3d("{roll: 6}"),
     "bad.yaml:14: obstacles.workspace3d.orientation.roll: state index 6 " + kOutOfRange6},
    {"PitchIsPosition", oriented3d("{roll: 3, pitch: 1}"),
     "bad.yaml:14: obstacles.workspace3d.orientation.pitch: state index 1 is already a "
     "position index (obstacles.workspace3d.position)"},
    {"YawIsRoll", oriented3d("{roll: 3, pitch: 4, yaw: 3}"),
     "bad.yaml:14: obstacles.workspace3d.orientation.yaw: state index 3 is already the index "
     "of obstacles.workspace3d.orientation.roll"},
    {"RobotSizeZero3d", workspace3d("[0, 1, 2]", "").edit("[0.5, 0.4, 0.1]", "[0.5, 0.4, 0]"),
     "bad.yaml:13: obstacles.workspace3d.robot.size[2]: must be positive, got 0"},
    {"BoxSizeNegative3d",
     workspace3d("[0, 1, 2]",
                 "    boxes:\n      - {center: [1, 1, 1], size: [1, 1, 1]}\n"
                 "      - {center: [1, 1, 1], size: [1, -2, 1]}\n"),
     "bad.yaml:16: obstacles.workspace3d.boxes[1].size[1]: must be positive, got -2"},
    {"PlanarAndSpatialWorkspace",
     whole(integrator(6, 3) + "obstacles:\n  workspace: {position: [0, 1], robot: {size: [1, 1]}}\n"
                              "  workspace3d: {position: [0, 1, 2], robot: {size: [1, 1, 1]}}\n"),
     "bad.yaml:10: obstacles: give at most one of 'workspace' (planar) or 'workspace3d' "
     "(spatial)"},
};

inline const std::vector<AcceptedCase> kWorkspace3dAccepted = {
    {"Workspace3dWithoutOrientationOrBoxes", workspace3d("[0, 1, 2]", "")},
    {"Workspace3dYawOnly", oriented3d("{yaw: 5}")},
    {"Workspace3dAnyIndexOrder", workspace3d("[5, 0, 3]", "    orientation: {pitch: 1}\n")},
    {"Workspace3dEmptyBoxList", workspace3d("[0, 1, 2]", "    boxes: []\n")},
    {"Workspace3dRotatedBox", box3d("{center: [1, 1, 1], size: [1, 2, 3], rpy: [0.1, -2, 7]}")},
};

inline const std::vector<InCodeCase> kWorkspace3dInCode = {
    // kBase is 2-D: the default position (0, 1, 2) does not fit.
    {"Workspace3dDefaultPositionIn2d",
     [](tie::Problem& q) {
       q.obstacles.workspace3d = tie::Workspace3d{};
       q.obstacles.workspace3d->robot_size = Eigen::Vector3d(1, 1, 1);
     },
     "problem: obstacles.workspace3d.position[2]: state index 2 is out of range (the state "
     "dimension is 2, so indices are 0 to 1)"},
    {"Workspace3dPositionTwice",
     [](tie::Problem& q) {
       q.obstacles.workspace3d = tie::Workspace3d{};
       q.obstacles.workspace3d->position = {1, 0, 1};
     },
     "problem: obstacles.workspace3d.position: the three state indices must differ, got 1 "
     "twice"},
    {"PlanarAndSpatialWorkspaceInCode",
     [](tie::Problem& q) {
       q.obstacles.workspace = tie::Workspace{};
       q.obstacles.workspace3d = tie::Workspace3d{};
     },
     "problem: obstacles: give at most one of 'workspace' (planar) or 'workspace3d' "
     "(spatial)"},
};

}  // namespace problem_file_cases
