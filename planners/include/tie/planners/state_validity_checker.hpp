#pragma once
// The planner's view of validity (as OMPL's base::StateValidityChecker): one question, asked at
// every propagation step. Implementations must be safe to call from several threads at once.
#include <Eigen/Dense>

namespace tie {

class StateValidityChecker {
 public:
  virtual ~StateValidityChecker() = default;
  virtual bool isValid(const Eigen::Ref<const Eigen::VectorXd>& x) const = 0;
};

}  // namespace tie
