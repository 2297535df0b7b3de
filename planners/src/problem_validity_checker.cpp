#include "tie/planners/problem_validity_checker.hpp"

namespace tie {

ProblemValidityChecker::ProblemValidityChecker(const Problem& problem)
    : bounds_(problem.state_bounds), boxes_(problem.obstacles.state_boxes) {
  if (problem.obstacles.workspace) {
    workspace_ = std::make_unique<WorkspaceCollision>(*problem.obstacles.workspace);
  }
  if (problem.obstacles.workspace3d) {
    workspace_ = std::make_unique<WorkspaceCollision>(*problem.obstacles.workspace3d);
  }
}

bool ProblemValidityChecker::isValid(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  if ((x.array() < bounds_.lower.array()).any() || (x.array() > bounds_.upper.array()).any()) {
    return false;
  }
  for (const Box& b : boxes_) {  // closed boxes: touching the boundary is a collision
    if ((x.array() >= b.lower.array()).all() && (x.array() <= b.upper.array()).all()) return false;
  }
  return !(workspace_ && workspace_->collides(x));
}

}  // namespace tie
