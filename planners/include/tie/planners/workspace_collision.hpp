#pragma once
// Workspace geometry checked with FCL: the robot body box at the state's position against the
// obstacle boxes, which live in an FCL dynamic-AABB-tree broadphase manager so many obstacles stay
// cheap. Planar (Workspace): the body at the planar position, rotated by the heading state if
// there is one, against boxes with an angle; spatial (Workspace3d): the body at the 3-D position,
// rotated by its roll / pitch / yaw states, against boxes with roll / pitch / yaw. All collision
// objects are built once; each thread reuses its own robot object.
#include <Eigen/Dense>
#include <memory>

#include "tie/engine/problem.hpp"

namespace tie {

class WorkspaceCollision {
 public:
  explicit WorkspaceCollision(const Workspace& workspace);
  explicit WorkspaceCollision(const Workspace3d& workspace);
  ~WorkspaceCollision();
  WorkspaceCollision(const WorkspaceCollision&) = delete;
  WorkspaceCollision& operator=(const WorkspaceCollision&) = delete;

  // True if the robot body at state x touches an obstacle box.
  bool collides(const Eigen::Ref<const Eigen::VectorXd>& x) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tie
