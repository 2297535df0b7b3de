#pragma once
// Part of a composed strategy (composed_strategy.hpp): how long a vertex with cost-to-come t may
// be propagated once the best cost is T.
#include <limits>

namespace tie {

class PropagationBound {
 public:
  virtual ~PropagationBound() = default;
  // <= 0: the vertex is not expanded.
  virtual double limit(double t, double best_cost) const = 0;
};

// No bound (SST as published).
class Unbounded final : public PropagationBound {
 public:
  double limit(double, double) const override { return std::numeric_limits<double>::infinity(); }
};

// IP (paper section VII): a vertex is propagated for at most the time left, T - t, so no vertex
// with t > T is expanded (+infinity before the first solution).
class RemainingTime final : public PropagationBound {
 public:
  double limit(double t, double best_cost) const override { return best_cost - t; }
};

}  // namespace tie
