#pragma once
// Spatial workspace geometry of a problem (docs/problem-files.md, obstacles.workspace3d): a body
// box placed at three position states and turned by up to three orientation states (roll, pitch,
// yaw), against obstacle boxes in 3-D. The planner checks it with FCL; this header only holds the
// data and the one rotation convention both the planner and the tests use.
#include <Eigen/Dense>
#include <array>
#include <optional>
#include <vector>

namespace tie {

// The rotation of roll r, pitch p, yaw y (radians, the aerospace Z-Y-X convention):
// R = Rz(y) Ry(p) Rx(r), which maps body coordinates to workspace coordinates.
inline Eigen::Matrix3d rollPitchYawRotation(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// A closed box of edge lengths `size` centred at `center`, turned by `rpy` = (roll, pitch, yaw).
struct WorkspaceBox3d {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();
};

// The body's pose from a state x: position (x[position[0]], x[position[1]], x[position[2]]), and
// roll / pitch / yaw from their state indices, 0 for an angle that has none.
struct Workspace3d {
  std::array<int, 3> position = {0, 1, 2};
  std::optional<int> roll, pitch, yaw;
  Eigen::Vector3d robot_size = Eigen::Vector3d::Zero();
  std::vector<WorkspaceBox3d> boxes;

  Eigen::Vector3d bodyPosition(const Eigen::Ref<const Eigen::VectorXd>& x) const {
    return {x[position[0]], x[position[1]], x[position[2]]};
  }
  Eigen::Matrix3d bodyRotation(const Eigen::Ref<const Eigen::VectorXd>& x) const {
    const auto angle = [&](const std::optional<int>& i) { return i ? x[*i] : 0.0; };
    return rollPitchYawRotation(angle(roll), angle(pitch), angle(yaw));
  }
};

}  // namespace tie
