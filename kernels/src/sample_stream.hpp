#pragma once
// One sample's RandomStream(seed, index), word by word, for the samplers whose draws depend on
// what came before (the uniform sampler draws a pair per candidate, then a box's n uniforms or an
// ellipsoid's normals and radius; Box-Muller's spare carries over from one candidate to the
// next). The same numbers as tie::RandomStream: Philox4x64-10 blocks (philox_streams.hpp), the
// same conversions to doubles, and exactly the same normals (exact_math.cpp: the engine's libm
// calls in its order).
#ifndef TIE_ISA_NS
#error "sample_stream.hpp belongs to the ISA region: include it after isa_begin.hpp"
#endif

#include "philox_streams.hpp"

namespace tie::kernels::detail::TIE_ISA_NS {

struct SampleStream {
  SampleStream(std::uint64_t seed, std::uint64_t stream) : seed_(seed), stream_(stream) {}

  std::uint64_t next() {
    if (used_ == 4) {
      philoxBlock(seed_, stream_, counter_++, block_);
      used_ = 0;
    }
    return block_[used_++];
  }
  double uniform() { return toUniform(next()); }
  double uniformOpenZero() { return toOpenZero(next()); }
  // RandomStream::normal: both values of a Box-Muller pair, the second kept as the spare.
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = uniformOpenZero();
    const double u2 = uniform();
    double c, s;
    exactPairs(&u1, &u2, 1, &c, &s);
    spare_ = s;
    has_spare_ = true;
    return c;
  }

 private:
  std::uint64_t seed_, stream_, counter_ = 0;
  std::uint64_t block_[4] = {};
  int used_ = 4;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace tie::kernels::detail::TIE_ISA_NS
