#include "tie/engine/reach_set.hpp"

namespace tie {

ReachSet::ReachSet(std::vector<Ellipsoid> members) : members_(std::move(members)) {
  for (int i = 1; i < static_cast<int>(members_.size()); ++i) {
    if (members_[i].logDet() < members_[smallest_].logDet()) smallest_ = i;
  }
}

bool ReachSet::contains(const Eigen::VectorXd& x) const {
  return containsExcept(x, -1);
}

bool ReachSet::containsExcept(const Eigen::VectorXd& x, int skip) const {
  for (int i = 0; i < static_cast<int>(members_.size()); ++i) {
    if (i != skip && !members_[i].contains(x)) return false;  // early exit on the first miss
  }
  return true;
}

}  // namespace tie
