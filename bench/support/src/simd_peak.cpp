// The FMA peak kernel (peak.hpp) of one vector ISA, compiled once per ISA like the kernels' hot
// loops (tie_isa_sources in kernels/CMakeLists.txt) and with their SIMD layer
// (kernels/src/simd.hpp), so that its vector width is the kernels' width for that ISA.
#include "isa_prelude.hpp"

#include "isa_begin.hpp"

#include "simd.hpp"

namespace tie::bench::TIE_ISA_NS {

namespace {
using namespace kernels::detail::TIE_ISA_NS::simd;
// Independent FMA chains: at least latency x pipes (4 x 2 on Zen 3-5 and recent Intel) to keep
// every FMA pipe busy, and all of them in registers with the two constants. AVX2 and SSE2 have 16
// vector registers: 16 chains spilled three to the stack (a store and a load in each of their
// iterations), which held BM_PeakFma to about 70% of the FMA rate and put BM_Membership "above
// 100% of peak" under those ISAs. AVX-512 has 32.
#if TIE_HAVE_AVX512
constexpr int kChains = 16;
#else
constexpr int kChains = 12;
#endif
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
