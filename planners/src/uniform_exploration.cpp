// Uniform exploration (and, through InformedPropagation, IP): uniform samples of the state bounds.
#include "tie/planners/uniform_exploration.hpp"

#include "tie/engine/random_stream.hpp"

namespace tie {

void UniformExploration::sampleBatch(double, std::uint64_t seed, std::uint64_t first_index,
                                     StateBatch samples) {
  for (Eigen::Index i = 0; i < samples.cols(); ++i) {
    RandomStream rng(seed, first_index + static_cast<std::uint64_t>(i));
    for (Eigen::Index j = 0; j < samples.rows(); ++j) {
      samples(j, i) = rng.uniform(bounds_.lower[j], bounds_.upper[j]);
    }
  }
}

}  // namespace tie
