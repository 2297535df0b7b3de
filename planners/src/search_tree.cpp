#include "tie/planners/search_tree.hpp"

#include <cassert>

namespace tie {

SearchTree::SearchTree(int state_dimension, int control_dimension)
    : n_(state_dimension), m_(control_dimension) {}

VertexId SearchTree::add(VertexId parent, const Eigen::Ref<const Eigen::VectorXd>& state,
                         const Eigen::Ref<const Eigen::VectorXd>& control, int steps, double cost) {
  VertexId v;
  if (!free_.empty()) {
    v = free_.back();
    free_.pop_back();
  } else {
    v = capacity();
    states_.resize(states_.size() + n_);
    controls_.resize(controls_.size() + m_);
    cost_.push_back(0.0);
    parent_.push_back(kNoVertex);
    steps_.push_back(0);
    children_.push_back(0);
    active_.push_back(0);
    alive_.push_back(0);
  }
  std::copy(state.data(), state.data() + n_, states_.begin() + std::size_t(v) * n_);
  std::copy(control.data(), control.data() + m_, controls_.begin() + std::size_t(v) * m_);
  parent_[v] = parent;
  steps_[v] = steps;
  cost_[v] = cost;
  children_[v] = 0;
  active_[v] = 1;
  alive_[v] = 1;
  if (parent != kNoVertex) ++children_[parent];
  ++live_;
  ++active_count_;
  return v;
}

VertexId SearchTree::remove(VertexId v) {
  assert(alive_[v] && children_[v] == 0);
  markInactive(v);
  alive_[v] = 0;
  --live_;
  const VertexId p = parent_[v];
  if (p != kNoVertex) --children_[p];
  parent_[v] = kNoVertex;
  pending_free_.push_back(v);
  return p;
}

void SearchTree::recycle() {
  free_.insert(free_.end(), pending_free_.begin(), pending_free_.end());
  pending_free_.clear();
}

}  // namespace tie
