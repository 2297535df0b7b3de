// Uniform samples of the state bounds (uniform exploration, IP, and every strategy before its
// first solution).
#include "tie/engine/random_stream.hpp"
#include "tie/planners/sampling.hpp"

namespace tie {

void UniformSampling::sampleBatch(double, std::uint64_t seed, std::uint64_t first_index,
                                  StateBatch samples) {
  for (Eigen::Index i = 0; i < samples.cols(); ++i) {
    RandomStream rng(seed, first_index + static_cast<std::uint64_t>(i));
    for (Eigen::Index j = 0; j < samples.rows(); ++j) {
      samples(j, i) = rng.uniform(bounds_.lower[j], bounds_.upper[j]);
    }
  }
}

}  // namespace tie
