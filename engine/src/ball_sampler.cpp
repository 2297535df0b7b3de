#include "tie/engine/ball_sampler.hpp"

#include <cmath>

namespace tie {

void sampleUnitBall(RandomStream& rng, Eigen::Ref<Eigen::VectorXd> z) {
  const auto n = z.size();
  double norm2 = 0.0;
  do {  // g = 0 has probability zero, but a zero direction must never be normalised
    for (Eigen::Index i = 0; i < n; ++i) z[i] = rng.normal();
    norm2 = z.squaredNorm();
  } while (norm2 == 0.0);
  const double radius = std::pow(rng.uniform(), 1.0 / static_cast<double>(n));
  z *= radius / std::sqrt(norm2);
}

Eigen::VectorXd sampleUnitBall(RandomStream& rng, int dimension) {
  Eigen::VectorXd z(dimension);
  sampleUnitBall(rng, z);
  return z;
}

Eigen::VectorXd sampleEllipsoid(RandomStream& rng, const Ellipsoid& ellipsoid) {
  return ellipsoid.fromUnitBall(sampleUnitBall(rng, ellipsoid.dimension()));
}

Eigen::VectorXd sampleBox(RandomStream& rng, const Eigen::VectorXd& lower,
                          const Eigen::VectorXd& upper) {
  Eigen::VectorXd x(lower.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) x[i] = rng.uniform(lower[i], upper[i]);
  return x;
}

}  // namespace tie
