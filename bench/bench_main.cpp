// tie_bench's entry point: Google Benchmark's, with the vector ISA of the kernels in the run's
// context ("tie_isa": the one in use and those the binary carries; TIE_ISA forces one), so that
// every figure can be traced to the kernels that produced it, and the CPUs the process may run
// on ("cpus_allowed"): on the 2-vCPU VMs we measure on, an unpinned process's scalar references
// ran 1.2-2x slower while the batched kernels did not, which inflates every batched / scalar
// ratio (docs/performance.md, "Pin when you measure"); pin with `taskset -c 0`.
#include <benchmark/benchmark.h>
#include <sched.h>

#include <exception>
#include <iostream>
#include <string>

#include "tie/kernels/isa.hpp"

int main(int argc, char** argv) {
  try {
    benchmark::AddCustomContext("tie_isa", tie::kernels::isaDescription());
    cpu_set_t allowed;
    const int cpus = sched_getaffinity(0, sizeof allowed, &allowed) == 0 ? CPU_COUNT(&allowed) : 0;
    benchmark::AddCustomContext(
        "cpus_allowed", std::to_string(cpus) + (cpus == 1 ? " (pinned)"
                                                          : " (not pinned: ratios to a scalar "
                                                            "reference are unreliable, pin with "
                                                            "taskset -c 0)"));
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
