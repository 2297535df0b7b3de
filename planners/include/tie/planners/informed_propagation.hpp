#pragma once
// IP (paper section VII): uniform samples, but once a solution of cost T exists a vertex with
// cost-to-come t > T is never expanded and is propagated for at most T - t.
#include "tie/planners/uniform_exploration.hpp"

namespace tie {

class InformedPropagation : public UniformExploration {
 public:
  using UniformExploration::UniformExploration;
  std::string name() const override { return "ip"; }
  double propagationLimit(double t, double best_cost) const override { return best_cost - t; }
};

}  // namespace tie
