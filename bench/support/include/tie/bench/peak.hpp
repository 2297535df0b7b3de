#pragma once
// Reference kernel for the attainable FP64 FMA rate of the vector ISA the kernels run with
// (tie::kernels::activeIsa(); the same width and the same SIMD layer): 16 independent FMA chains
// (enough to cover FMA latency x throughput on current x86 cores), `iterations` rounds. Returns
// the floating-point operations done (2 per lane per FMA, or per multiply and add where the ISA
// has no FMA); `sink` receives a value depending on all chains so that nothing is optimised away.
#include <cstdint>

namespace tie::bench {

double peakFma(std::int64_t iterations, double* sink);
// Doubles per vector register in the kernels' hot loops for that ISA (8 AVX-512, 4 AVX2, 2 the
// baseline's SSE2, 1 with TIE_KERNELS_SIMD=OFF).
int simdWidth();

}  // namespace tie::bench
