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

// The goal set: the closed ball |P x - center| <= radius, P picking the state coordinates
// `indices` (all of them when empty); the other coordinates are free within the state bounds (a
// position within 0.05, any velocity: Kino-PAX's goals, and many OMPL users'). center has one
// entry per picked coordinate.
struct GoalRegion {
  Eigen::VectorXd center;
  double radius = 0.0;
  std::vector<int> indices;  // strictly increasing state coordinates; empty = all

  bool partial() const { return !indices.empty(); }
  // |P x - center|: the distance of x from the goal's centre in the goal's coordinates.
  double centerDistance(const Eigen::VectorXd& x) const;
  bool contains(const Eigen::VectorXd& x) const { return centerDistance(x) <= radius; }
  // The full state with `point` (one entry per goal coordinate) in the goal's coordinates and
  // `rest` in the others; embed(rest) puts the centre there.
  Eigen::VectorXd embed(const Eigen::VectorXd& rest, const Eigen::VectorXd& point) const;
  Eigen::VectorXd embed(const Eigen::VectorXd& rest) const { return embed(rest, center); }
};

// An axis-aligned ellipsoid sum_i ((x_i - center_i) / axes_i)^2 <= 1 (every axis > 0).
struct AxisEllipsoid {
  Eigen::VectorXd center, axes;
  bool contains(const Eigen::VectorXd& x) const {
    return ((x - center).array() / axes.array()).matrix().squaredNorm() <= 1.0;
  }
};

// A sound outer ellipsoid of goal ∩ state bounds, where the library's backward sets start: the
// ball itself for a goal on every coordinate. For a goal on k of n coordinates, goal ∩ bounds
// lies in the product of the k-ball (radius r) and the box of the n - k free coordinates (half
// widths h_j), which lies in the ellipsoid with axes a = r sqrt(n / k) and b_j = h_j sqrt(n):
// |y|^2 / a^2 <= k / n and sum_j z_j^2 / b_j^2 <= (n - k) / n add up to at most 1 (the split
// k / n : (n - k) / n is the one of least volume), with equality at the box's corners.
AxisEllipsoid outerGoalEllipsoid(const GoalRegion& goal, const Box& state_bounds);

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
