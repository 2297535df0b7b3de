#pragma once
// One stored set of the library at one grid point: the INTERSECTION of its member ellipsoids
// (the trace-weighted one first, then the direction-tight ones). A point is in the set iff it is
// in every member.
#include <vector>

#include "tie/engine/ellipsoid.hpp"

namespace tie {

class ReachSet {
 public:
  ReachSet() = default;
  explicit ReachSet(std::vector<Ellipsoid> members);

  const std::vector<Ellipsoid>& members() const { return members_; }
  // The member of least volume: the one to sample from.
  const Ellipsoid& smallest() const { return members_[smallest_]; }
  int smallestIndex() const { return smallest_; }
  double logDet() const { return members_[smallest_].logDet(); }
  bool contains(const Eigen::VectorXd& x) const;
  // Contained in every member except `skip` (used after sampling from member `skip`).
  bool containsExcept(const Eigen::VectorXd& x, int skip) const;

 private:
  std::vector<Ellipsoid> members_;
  int smallest_ = 0;
};

}  // namespace tie
