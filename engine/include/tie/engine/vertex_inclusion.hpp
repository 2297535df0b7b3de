#pragma once
// Algorithm 2 with the sound tau grid (docs/reachability.md section 5): a candidate vertex v with
// cost-to-come t is kept iff t <= T and v is in the backward set of the inflated goal at some
// horizon k delta, k = 0 .. ceil((T - t) / delta). Horizons beyond the library cannot be tested,
// so such a vertex is kept (the sound answer).
// TauGrid::paper is the paper's literal test (k = 1 .. floor((T - t)/delta)) for comparison; it
// drops states that reach the goal between grid points.
#include <Eigen/Dense>

#include "tie/engine/reach_library.hpp"

namespace tie {

enum class TauGrid { sound, paper };

class VertexInclusion {
 public:
  explicit VertexInclusion(const ReachLibrary& library, TauGrid grid = TauGrid::sound)
      : library_(&library), grid_(grid) {}

  bool include(const Eigen::VectorXd& v, double t, double T) const;
  // The horizon index range [first, last] Alg. 2 tests for (t, T); last < first means none.
  // `beyond` is set when the range reaches past the library (sound grid: the vertex is kept).
  void horizonRange(double t, double T, int& first, int& last, bool& beyond) const;
  // x in the time-informed set Omega(T): some grid time t_k with x in F_k and include(x, t_k, T).
  bool inTimeInformedSet(const Eigen::VectorXd& x, double T) const;

 private:
  const ReachLibrary* library_;
  TauGrid grid_;
};

}  // namespace tie
