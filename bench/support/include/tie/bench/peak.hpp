#pragma once
// Reference kernel for the attainable FP64 FMA rate with the widest vector ISA the kernels are
// compiled with: 16 independent FMA chains (enough to cover FMA latency x throughput on current
// x86 cores), `iterations` rounds. Returns the floating-point operations done (2 per lane per FMA);
// `sink` receives a value depending on all chains so that nothing is optimised away.
// (tie_bench_support: compiled with the kernels' hot-loop flags, bench/support/CMakeLists.txt.)
#include <cstdint>

namespace tie::bench {

double peakFma(std::int64_t iterations, double* sink);
// Doubles per vector register in the kernels' hot loops (8 AVX-512, 4 AVX2, 1 scalar build).
int simdWidth();

}  // namespace tie::bench
