#pragma once
// Validity as a problem file defines it: inside the state bounds, outside every closed
// state-space box, and (if the problem has a planar or a spatial workspace) no collision of the
// robot body (FCL).
#include <memory>

#include "tie/engine/problem.hpp"
#include "tie/planners/state_validity_checker.hpp"
#include "tie/planners/workspace_collision.hpp"

namespace tie {

class ProblemValidityChecker : public StateValidityChecker {
 public:
  explicit ProblemValidityChecker(const Problem& problem);
  bool isValid(const Eigen::Ref<const Eigen::VectorXd>& x) const override;

 private:
  Box bounds_;
  std::vector<Box> boxes_;
  std::unique_ptr<WorkspaceCollision> workspace_;
};

}  // namespace tie
