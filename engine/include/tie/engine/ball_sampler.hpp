#pragma once
// Uniform samples in the unit n-ball (section 6): z = g / ||g|| * w^(1/n), g ~ N(0, I), w ~ U(0,1),
// and through x = q + L z uniform samples in an ellipsoid.
#include <Eigen/Dense>

#include "tie/engine/ellipsoid.hpp"
#include "tie/engine/random_stream.hpp"

namespace tie {

// Writes a uniform sample of the unit ball into z (z.size() is the dimension).
void sampleUnitBall(RandomStream& rng, Eigen::Ref<Eigen::VectorXd> z);
Eigen::VectorXd sampleUnitBall(RandomStream& rng, int dimension);
Eigen::VectorXd sampleEllipsoid(RandomStream& rng, const Ellipsoid& ellipsoid);
// Uniform in a box.
Eigen::VectorXd sampleBox(RandomStream& rng, const Eigen::VectorXd& lower,
                          const Eigen::VectorXd& upper);

}  // namespace tie
