#pragma once
// The SST tree as an index-based arena: vertex i's state, control and bookkeeping live at index i
// of flat arrays, so nothing is allocated per vertex once the arrays have grown. Removed slots are
// recycled only when the caller says so (after a batch round), so an index held by an in-flight
// extension never silently points to a different vertex.
#include <Eigen/Dense>
#include <cstdint>
#include <vector>

namespace tie {

using VertexId = std::int32_t;
inline constexpr VertexId kNoVertex = -1;

class SearchTree {
 public:
  SearchTree(int state_dimension, int control_dimension);

  VertexId add(VertexId parent, const Eigen::Ref<const Eigen::VectorXd>& state,
               const Eigen::Ref<const Eigen::VectorXd>& control, int steps, double cost);
  // Removes a childless vertex and returns its parent (whose child count drops by one).
  VertexId remove(VertexId v);
  // Makes removed slots reusable.
  void recycle();

  int stateDimension() const { return n_; }
  int controlDimension() const { return m_; }
  Eigen::Map<const Eigen::VectorXd> state(VertexId v) const {
    return Eigen::Map<const Eigen::VectorXd>(states_.data() + std::size_t(v) * n_, n_);
  }
  Eigen::Map<const Eigen::VectorXd> control(VertexId v) const {
    return Eigen::Map<const Eigen::VectorXd>(controls_.data() + std::size_t(v) * m_, m_);
  }
  VertexId parent(VertexId v) const { return parent_[v]; }
  int steps(VertexId v) const { return steps_[v]; }
  double cost(VertexId v) const { return cost_[v]; }
  int children(VertexId v) const { return children_[v]; }
  bool active(VertexId v) const { return active_[v] != 0; }
  bool alive(VertexId v) const { return alive_[v] != 0; }

  std::size_t size() const { return live_; }  // vertices in the tree
  std::size_t activeCount() const { return active_count_; }
  VertexId capacity() const { return static_cast<VertexId>(parent_.size()); }

 private:
  int n_, m_;
  std::vector<double> states_, controls_, cost_;
  std::vector<VertexId> parent_;
  std::vector<int> steps_, children_;
  std::vector<std::uint8_t> active_, alive_;
  std::vector<VertexId> free_, pending_free_;
  std::size_t live_ = 0, active_count_ = 0;

 public:
  void markInactive(VertexId v) {
    if (active_[v]) {
      active_[v] = 0;
      --active_count_;
    }
  }
};

}  // namespace tie
