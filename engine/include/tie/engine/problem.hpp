#pragma once
// A planning problem as the problem files describe it (docs/problem-files.md): the system and the
// task, i.e. the linear model with its control set, the state bounds, start, goal ball and
// obstacles. How it is planned (the planner's and the reachability library's parameters) is a
// PlanConfig (plan_config.hpp), apart from the problem, so that one problem can be planned with
// several configurations.
#include <Eigen/Dense>
#include <optional>
#include <string>
#include <vector>

#include "tie/engine/limits.hpp"
#include "tie/engine/linear_system.hpp"
#include "tie/engine/workspace3d.hpp"

namespace tie {

// Closed axis-aligned box.
struct Box {
  Eigen::VectorXd lower, upper;
  bool contains(const Eigen::VectorXd& x) const {
    return (x.array() >= lower.array()).all() && (x.array() <= upper.array()).all();
  }
};

struct GoalRegion {
  Eigen::VectorXd center;
  double radius = 0.0;  // goal set E(center, radius^2 I)
  bool contains(const Eigen::VectorXd& x) const {
    return (x - center).squaredNorm() <= radius * radius;
  }
};

struct WorkspaceBox {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  Eigen::Vector2d size = Eigen::Vector2d::Zero();
  double angle = 0.0;  // radians, counter-clockwise
};

// Planar geometry checked by the planner (FCL): a body box at the state's planar position,
// rotated by the heading state if there is one, against obstacle boxes.
struct Workspace {
  int x_index = 0, y_index = 1;
  std::optional<int> heading;
  Eigen::Vector2d robot_size = Eigen::Vector2d::Zero();
  std::vector<WorkspaceBox> boxes;
};

// At most one of `workspace` (planar) and `workspace3d` (spatial) is given.
struct Obstacles {
  std::vector<Box> state_boxes;
  std::optional<Workspace> workspace;
  std::optional<Workspace3d> workspace3d;
};

struct Problem {
  std::string name;
  std::string description;
  std::string source;  // the file it was read from ("" if built in code)
  LinearSystem system;
  Box state_bounds;
  Eigen::VectorXd start;
  GoalRegion goal;
  Obstacles obstacles;

  int dimension() const { return system.stateDimension(); }
  // True iff x lies in one of the closed state-space boxes (obstacles.state_boxes); the state
  // bounds and the workspace geometry (the planner's, via FCL) are not considered here.
  bool inStateBoxObstacle(const Eigen::VectorXd& x) const;
};

}  // namespace tie
