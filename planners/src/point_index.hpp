#pragma once
// Exact nearest-neighbour search over points that live elsewhere (the SST tree's flat state
// arrays, the witness array), with queries that write nothing: any number of threads may query
// at once while no thread changes the index. That is why the planner does not use OMPL 1.5's
// NearestNeighborsGNAT: its const nearestR / nearestK advance a `mutable` visiting offset (a data
// race when the B extensions of a round query in parallel), and with equal distances its answer
// depends on that visit order.
//
// The index is nanoflann's dynamic k-d tree (Debian's libnanoflann-dev: a forest of static trees
// of sizes 2^i, lazy deletion, const queries) over an append-only list of slots, each naming a
// point id; the points themselves are read through `Points` (no copy). Answers do not depend on
// how the forest happens to be shaped: every query is exact, and ties in distance go to the lower
// id, so two indexes holding the same ids answer alike whatever order the ids came in.
//
// `Points` provides `int dimension() const` and `const double* point(std::int32_t id) const`.
#include <nanoflann.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <vector>

namespace tie {

template <class Points>
class PointIndex {
 public:
  using Id = std::int32_t;
  static constexpr Id kNone = -1;

  explicit PointIndex(const Points& points) : points_(&points) { reset(); }
  // nanoflann keeps a reference to dataset_, which points back here: the index stays in place.
  PointIndex(const PointIndex&) = delete;
  PointIndex& operator=(const PointIndex&) = delete;

  // Adds ids (not already in the index); not concurrently with queries.
  void add(std::span<const Id> ids) {
    if (ids.empty()) return;
    const auto first = static_cast<std::uint32_t>(slot_id_.size());
    for (const Id id : ids) {
      if (std::size_t(id) >= id_slot_.size()) id_slot_.resize(std::size_t(id) + 1, kNoSlot);
      id_slot_[std::size_t(id)] = static_cast<std::int64_t>(slot_id_.size());
      slot_id_.push_back(id);
    }
    tree_->addPoints(first, static_cast<std::uint32_t>(slot_id_.size() - 1));
    live_ += ids.size();
  }
  void add(Id id) { add(std::span<const Id>(&id, 1)); }

  // Removes an id (lazily: its slot is skipped by every query until the next rebuild).
  void remove(Id id) {
    if (std::size_t(id) >= id_slot_.size() || id_slot_[std::size_t(id)] == kNoSlot) return;
    tree_->removePoint(std::size_t(id_slot_[std::size_t(id)]));
    id_slot_[std::size_t(id)] = kNoSlot;
    --live_;
  }

  // Replaces the contents by `ids` (one balanced build; frees the removed slots).
  void rebuild(std::span<const Id> ids) {
    reset();
    add(ids);
  }

  std::size_t size() const { return live_; }

  // The id nearest to q among those accept(id) is true for (ties: the lower id), or kNone.
  template <class Accept>
  Id nearest(const double* q, const Accept& accept) const {
    return nearestBelow(q, kInfinity, accept);
  }

  // nearest(q, accept) among the ids within `radius` of q, or kNone: the same answer whenever
  // the nearest is that close, found without visiting the far parts of the tree. The search
  // bound is just above radius^2 (1 + 1e-9), a hair wide, so that a caller that decides "within
  // radius" with its own arithmetic (another summation order) is offered every id it would
  // accept, and a radius of 0 still finds a point at q itself.
  template <class Accept>
  Id nearestWithin(const double* q, double radius, const Accept& accept) const {
    return nearestBelow(q, justAbove(radius * radius * (1.0 + 1e-9)), accept);
  }

  // within(q, radius, visit) over the ids accept(id) holds for, in one traversal with
  // nearest(q, accept): visit is called for every accepted id within radius and kNone returned,
  // or, when none is that close, the nearest accepted id is returned (ties: the lower id). One
  // traversal where within-then-nearest took two whenever the ball was empty.
  template <class Visit, class Accept>
  Id withinElseNearest(const double* q, double radius, const Visit& visit,
                       const Accept& accept) const {
    WithinElseNearestSet<Visit, Accept> result{this, &visit, &accept, justAbove(radius * radius)};
    tree_->findNeighbors(result, q, nanoflann::SearchParams());
    return result.any ? kNone : result.best;
  }

  // visit(id, squared distance) for every id with ||point(id) - q|| <= radius, in no fixed order.
  template <class Visit>
  void within(const double* q, double radius, const Visit& visit) const {
    WithinSet<Visit> result{this, &visit, justAbove(radius * radius)};
    tree_->findNeighbors(result, q, nanoflann::SearchParams());
  }

 private:
  static constexpr std::int64_t kNoSlot = -1;
  static constexpr double kInfinity = std::numeric_limits<double>::infinity();

  // The next double above x: the bound nanoflann compares with `<`, so that points at exactly x
  // still come in.
  static double justAbove(double x) { return std::nextafter(x, kInfinity); }

  // The nearest accepted id among those with squared distance below `bound` (ties: the lower id),
  // or kNone.
  template <class Accept>
  Id nearestBelow(const double* q, double bound, const Accept& accept) const {
    NearestSet<Accept> result{this, &accept, kNone, kInfinity, bound};
    tree_->findNeighbors(result, q, nanoflann::SearchParams());
    return result.best;
  }

  // nanoflann's view of the points: slot s is point(slot_id_[s]).
  struct Dataset {
    const PointIndex* self;
    std::size_t kdtree_get_point_count() const { return self->slot_id_.size(); }
    double kdtree_get_pt(std::size_t slot, std::size_t d) const {
      return self->points_->point(self->slot_id_[slot])[d];
    }
    template <class Box>
    bool kdtree_get_bbox(Box&) const {
      return false;
    }
  };
  using Tree =
      nanoflann::KDTreeSingleIndexDynamicAdaptor<nanoflann::L2_Simple_Adaptor<double, Dataset>,
                                                 Dataset, -1, std::uint32_t>;

  // Result sets (nanoflann's concept): addPoint is offered points closer than worstDist().
  template <class Accept>
  struct NearestSet {
    using DistanceType = double;
    using IndexType = std::uint32_t;
    const PointIndex* self;
    const Accept* accept;
    Id best = kNone;
    double best_d2 = kInfinity;
    // The caller's bound until a point comes in, then the next double above best_d2 (points at
    // exactly the best distance still come in, for the tie-break by id). nanoflann asks for it
    // at every node it visits, so it is kept here and recomputed only when the best changes (a
    // libm call each time was 4% of a uniform plan on quadrotor).
    double bound = kInfinity;
    std::size_t size() const { return best == kNone ? 0 : 1; }
    bool full() const { return best != kNone; }
    double worstDist() const { return bound; }
    bool addPoint(double d2, std::uint32_t slot) {
      const Id id = self->slot_id_[slot];
      if ((d2 < best_d2 || (d2 == best_d2 && id < best)) && (*accept)(id)) {
        best = id;
        best_d2 = d2;
        bound = justAbove(d2);
      }
      return true;
    }
  };

  template <class Visit>
  struct WithinSet {
    using DistanceType = double;
    using IndexType = std::uint32_t;
    const PointIndex* self;
    const Visit* visit;
    double bound;  // just above radius^2: nanoflann offers only d2 < worstDist()
    std::size_t size() const { return 0; }
    bool full() const { return true; }
    double worstDist() const { return bound; }
    bool addPoint(double d2, std::uint32_t slot) {
      (*visit)(self->slot_id_[slot], d2);
      return true;
    }
  };

  template <class Visit, class Accept>
  struct WithinElseNearestSet {
    using DistanceType = double;
    using IndexType = std::uint32_t;
    const PointIndex* self;
    const Visit* visit;
    const Accept* accept;
    double ball;       // just above radius^2, as WithinSet's bound
    bool any = false;  // an accepted id within the ball was visited
    Id best = kNone;   // else the nearest accepted id so far
    double best_d2 = kInfinity;
    double bound = kInfinity;  // just above best_d2 until `any` (best_d2 >= ball), then ball
    std::size_t size() const { return 0; }
    bool full() const { return true; }
    double worstDist() const { return bound; }
    bool addPoint(double d2, std::uint32_t slot) {
      const Id id = self->slot_id_[slot];
      if (!(*accept)(id)) return true;
      if (d2 < ball) {
        (*visit)(id, d2);
        any = true;
        bound = ball;
      } else if (!any && (d2 < best_d2 || (d2 == best_d2 && id < best))) {
        best = id;
        best_d2 = d2;
        bound = justAbove(d2);  // d2 >= ball here
      }
      return true;
    }
  };

  void reset() {
    slot_id_.clear();
    id_slot_.assign(id_slot_.size(), kNoSlot);
    live_ = 0;
    dataset_ = Dataset{this};
    tree_ =
        std::make_unique<Tree>(points_->dimension(), dataset_,
                               nanoflann::KDTreeSingleIndexAdaptorParams(kLeafSize), kMaxPoints);
  }

  // Leaves of up to 16 points are scanned linearly; 2^31 points at most (int32 ids).
  static constexpr std::size_t kLeafSize = 16;
  static constexpr std::size_t kMaxPoints = std::size_t(1) << 31;

  const Points* points_;
  std::vector<Id> slot_id_;            // slot -> point id
  std::vector<std::int64_t> id_slot_;  // point id -> slot, kNoSlot if not in the index
  std::size_t live_ = 0;
  Dataset dataset_{this};
  std::unique_ptr<Tree> tree_;
};

}  // namespace tie
