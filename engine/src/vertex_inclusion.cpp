#include "tie/engine/vertex_inclusion.hpp"

#include <algorithm>
#include <cmath>

namespace tie {

void VertexInclusion::horizonRange(double t, double T, int& first, int& last, bool& beyond) const {
  const double steps = (T - t) / library_->delta();
  // If a trajectory through v reaches the goal at h* <= T - t, then at k = ceil(h*/delta) <=
  // ceil((T - t)/delta) it is inside the inflated goal, so v is in backward(k) (sound grid); the
  // paper's grid is tau in {t + delta, t + 2 delta, ..., T}.
  first = grid_ == TauGrid::sound ? 0 : 1;
  const double k = grid_ == TauGrid::sound ? std::ceil(steps) : std::floor(steps);
  // Compared as doubles: a horizon beyond int range must not wrap to a negative index.
  beyond = !(k <= double(library_->lastIndex()));
  last = beyond ? library_->lastIndex() : static_cast<int>(std::max(k, -1.0));
}

bool VertexInclusion::include(const Eigen::VectorXd& v, double t, double T) const {
  if (t > T) return false;  // line 2
  int first = 0, last = -1;
  bool beyond = false;
  horizonRange(t, T, first, last, beyond);
  if (beyond && grid_ == TauGrid::sound) return true;  // untestable horizons: keep (sound)
  for (int k = first; k <= last; ++k) {
    if (library_->backward(k).contains(v)) return true;
  }
  return false;
}

bool VertexInclusion::inTimeInformedSet(const Eigen::VectorXd& x, double T) const {
  const int last = static_cast<int>(
      std::clamp(std::floor(T / library_->delta()), -1.0, double(library_->lastIndex())));
  for (int k = 0; k <= last; ++k) {
    if (library_->forward(k).contains(x) && include(x, k * library_->delta(), T)) return true;
  }
  return false;
}

}  // namespace tie
