# tie_bench_support: inputs and reference kernels shared by the benchmarks (tie_bench) and the
# kernels' tests; not installed, not part of any tie:: library. workload.hpp builds realistic
# Alg. 2 vertex batches; chain_problem.hpp problems of any even dimension; peak.hpp is the FMA
# peak the membership kernel is measured against, compiled once per ISA like the kernels' hot
# loops (tie_isa_sources, kernels/CMakeLists.txt) and with their SIMD layer, so that both use the
# same vector ISA; isa_sweep.hpp runs the kernels' tests once per ISA.
add_library(tie_bench_support STATIC src/workload.cpp src/peak.cpp src/chain_problem.cpp
  src/isa_sweep.cpp)
target_include_directories(tie_bench_support
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${PROJECT_SOURCE_DIR}/kernels/src)  # simd.hpp and the ISA region, for simd_peak.cpp
target_link_libraries(tie_bench_support PUBLIC tie::engine tie::kernels)
tie_isa_sources(tie_bench_support LINK tie::kernels SOURCES src/simd_peak.cpp)
