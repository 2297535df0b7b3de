#include "tie/engine/problem.hpp"

namespace tie {

bool Problem::inStateBoxObstacle(const Eigen::VectorXd& x) const {
  for (const Box& box : obstacles.state_boxes) {
    if (box.contains(x)) return true;
  }
  return false;
}

}  // namespace tie
