#pragma once
// Counter-based random streams (Random123's Philox4x64-10): draw j of stream (seed, id) is a pure
// function of (seed, id, j). So a batch can give every sample its own stream and get the same
// numbers whatever the thread count, block size or order of evaluation.
#include <Random123/philox.h>

#include <cstdint>

namespace tie {

class RandomStream {
 public:
  RandomStream(std::uint64_t seed, std::uint64_t stream) : key_{{seed, stream}} {}

  std::uint64_t nextU64() {
    if (used_ == 4) refill();
    return block_.v[used_++];
  }
  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(nextU64() >> 11) * 0x1.0p-53; }
  // Uniform in (0, 1]: safe for log().
  double uniformOpenZero() { return (static_cast<double>(nextU64() >> 11) + 1.0) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Standard normal by Box-Muller (both values of a pair are used).
  double normal();

 private:
  void refill() {
    block_ = r123::Philox4x64{}(r123::Philox4x64::ctr_type{{counter_++, 0, 0, 0}}, key_);
    used_ = 0;
  }
  r123::Philox4x64::key_type key_;
  r123::Philox4x64::ctr_type block_{};
  std::uint64_t counter_ = 0;
  int used_ = 4;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace tie
