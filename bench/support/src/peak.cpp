// The FMA peak (peak.hpp) for the ISA the kernels run with: each ISA's version is compiled in
// simd_peak.cpp; this baseline file calls the one of tie::kernels::activeIsa().
#include "tie/bench/peak.hpp"

#include <string_view>

#include "tie/kernels/isa.hpp"

namespace tie::bench {

// Declared per ISA carried (TIE_KERNELS_CARRY_*, tie_isa_sources); defined in simd_peak.cpp.
#define TIE_PEAK_OF(isa)                                 \
  namespace isa {                                        \
  double peakFma(std::int64_t iterations, double* sink); \
  int simdWidth();                                       \
  }
#if TIE_KERNELS_CARRY_AVX512
TIE_PEAK_OF(avx512)
#endif
#if TIE_KERNELS_CARRY_AVX2
TIE_PEAK_OF(avx2)
#endif
TIE_PEAK_OF(baseline)
#undef TIE_PEAK_OF

double peakFma(std::int64_t iterations, double* sink) {
  const std::string_view isa = kernels::activeIsa();
#if TIE_KERNELS_CARRY_AVX512
  if (isa == "avx512") return avx512::peakFma(iterations, sink);
#endif
#if TIE_KERNELS_CARRY_AVX2
  if (isa == "avx2") return avx2::peakFma(iterations, sink);
#endif
  return baseline::peakFma(iterations, sink);
}

int simdWidth() {
  const std::string_view isa = kernels::activeIsa();
#if TIE_KERNELS_CARRY_AVX512
  if (isa == "avx512") return avx512::simdWidth();
#endif
#if TIE_KERNELS_CARRY_AVX2
  if (isa == "avx2") return avx2::simdWidth();
#endif
  return baseline::simdWidth();
}

}  // namespace tie::bench
