// Realistic vertex workloads (workload.hpp).
#include "tie/bench/workload.hpp"

#include <cmath>

#include "tie/engine/ball_sampler.hpp"
#include "tie/engine/problem.hpp"
#include "tie/engine/random_stream.hpp"
#include "tie/engine/reach_library.hpp"

namespace tie::bench {

VertexWorkload makeVertexWorkload(const ReachLibrary& lib, const Box& bounds, double T,
                                  std::size_t count, std::uint64_t seed) {
  VertexWorkload w;
  const int n = lib.dimension();
  w.dimension = n;
  w.T = T;
  w.states.resize(count * n);
  w.cost_to_come.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    RandomStream rng(seed, i);
    const double t = rng.uniform(0.0, T);
    const double kind = rng.uniform();
    Eigen::VectorXd x;
    const int last_tested =
        std::min(lib.lastIndex(), static_cast<int>(std::ceil((T - t) / lib.delta())));
    const int kb = static_cast<int>(rng.uniform() * (last_tested + 1)) % (last_tested + 1);
    if (kind < 0.40) {
      x = sampleEllipsoid(rng, lib.forward(lib.nearestIndex(t)).smallest());
    } else if (kind < 0.70) {
      x = sampleEllipsoid(rng, lib.backward(kb).smallest());
    } else if (kind < 0.95) {
      x = sampleBox(rng, bounds.lower, bounds.upper);
    } else {
      const auto& members = lib.backward(kb).members();
      const Ellipsoid& e = members[rng.nextU64() % members.size()];
      Eigen::VectorXd z = sampleUnitBall(rng, n);
      z.normalize();
      x = e.fromUnitBall(z * (1.0 + 1e-12 * (2.0 * rng.uniform() - 1.0)));
    }
    for (int d = 0; d < n; ++d) w.states[i * n + d] = x[d];
    w.cost_to_come[i] = t;
  }
  return w;
}

}  // namespace tie::bench
