// The FMA peak kernel (peak.hpp) of one vector ISA, compiled once per ISA like the kernels' hot
// loops (tie_isa_sources in kernels/CMakeLists.txt) and with their SIMD layer
// (kernels/src/simd.hpp), so that its vector width is the kernels' width for that ISA.
#include "isa_prelude.hpp"

#include "isa_begin.hpp"

#include "simd.hpp"

namespace tie::bench::TIE_ISA_NS {

namespace {
using namespace kernels::detail::TIE_ISA_NS::simd;
constexpr int kChains = 16;
}  // namespace

double peakFma(std::int64_t iterations, double* sink) {
  vd acc[kChains];
  for (int c = 0; c < kChains; ++c) acc[c] = splat<W>(1.0 + 1e-3 * c);
  const vd a = splat<W>(0.999999999), b = splat<W>(1e-9);
  for (std::int64_t it = 0; it < iterations; ++it) {
    for (int c = 0; c < kChains; ++c) {
      acc[c] = madd(acc[c], a, b);  // one FMA instruction where the ISA has one
    }
  }
  vd total{};
  for (int c = 0; c < kChains; ++c) total += acc[c];
  *sink = hsum<W>(total);
  return double(iterations) * kChains * W * 2.0;
}

int simdWidth() {
  return W;
}

}  // namespace tie::bench::TIE_ISA_NS

#include "isa_end.hpp"
