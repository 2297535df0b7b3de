// tie_bench's entry point: Google Benchmark's, with the vector ISA of the kernels in the run's
// context ("tie_isa": the one in use and those the binary carries; TIE_ISA forces one), so that
// every figure can be traced to the kernels that produced it.
#include <benchmark/benchmark.h>

#include <exception>
#include <iostream>

#include "tie/kernels/isa.hpp"

int main(int argc, char** argv) {
  try {
    benchmark::AddCustomContext("tie_isa", tie::kernels::isaDescription());
  } catch (const std::exception& e) {  // an unusable TIE_ISA
    std::cerr << "tie_bench: " << e.what() << "\n";
    return 2;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
