#pragma once
// The witnesses a planner round creates while it commits its candidates in slot order. Each
// commit asks which of them lies within the pruning radius of its state (the witnesses of earlier
// rounds are answered by the planner's witness index, built before the round). A scan of all of
// them made a round of B candidates cost B^2 distances (13 s for B = 65536); past a few dozen
// they go into a k-d tree of their own (the planner's PointIndex over local ids), so a round costs
// B log B. Both paths give the same answer: every witness within the radius is offered, the
// caller computes the distances itself and breaks ties by id.
#include <cstdint>
#include <vector>

#include "point_index.hpp"
#include "tie/planners/search_tree.hpp"

namespace tie {

template <class WitnessPoints>
class RoundWitnesses {
 public:
  explicit RoundWitnesses(const WitnessPoints& witnesses)
      : local_{&witnesses, &ids_}, index_(local_) {}
  RoundWitnesses(const RoundWitnesses&) = delete;
  RoundWitnesses& operator=(const RoundWitnesses&) = delete;

  void clear() {
    if (indexed_ > 0) index_.rebuild({});
    ids_.clear();
    indexed_ = 0;
  }
  void add(VertexId w) { ids_.push_back(w); }
  const std::vector<VertexId>& ids() const { return ids_; }
  bool empty() const { return ids_.empty(); }

  // visit(w) for every witness of the round within `radius` of q (and possibly a few more just
  // outside it: the caller decides with its own distances).
  template <class Visit>
  void within(const double* q, double radius, const Visit& visit) {
    if (ids_.size() <= kScan) {
      for (const VertexId w : ids_) visit(w);
      return;
    }
    if (indexed_ < ids_.size()) {
      std::vector<std::int32_t> fresh;
      for (std::size_t k = indexed_; k < ids_.size(); ++k) fresh.push_back(std::int32_t(k));
      index_.add(fresh);
      indexed_ = ids_.size();
    }
    // A hair above the radius, so that rounding in the index's squared distances never drops a
    // witness the caller's own distance puts inside.
    index_.within(q, radius * (1.0 + 1e-9) + 1e-300,
                  [&](std::int32_t local, double) { visit(ids_[std::size_t(local)]); });
  }

 private:
  // Below this many, a scan is cheaper than the index.
  static constexpr std::size_t kScan = 64;

  // The round's witnesses by local index 0 .. size - 1.
  struct LocalPoints {
    const WitnessPoints* witnesses;
    const std::vector<VertexId>* ids;
    int dimension() const { return witnesses->dimension(); }
    const double* point(std::int32_t local) const {
      return witnesses->point((*ids)[std::size_t(local)]);
    }
  };

  std::vector<VertexId> ids_;
  LocalPoints local_;
  PointIndex<LocalPoints> index_;
  std::size_t indexed_ = 0;
};

}  // namespace tie
