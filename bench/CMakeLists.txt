# Google Benchmark binaries. Speed claims in docs/ come from these, as ratios within one run.
add_executable(tie_bench
  bench_main.cpp
  bench_library_build.cpp
  bench_planner.cpp
)
target_link_libraries(tie_bench PRIVATE tie::engine tie::planners tie::ompl benchmark::benchmark)
target_compile_definitions(tie_bench PRIVATE TIE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Batched kernels vs the scalar reference (bench_kernels.cpp, docs/performance.md).
target_sources(tie_bench PRIVATE bench_kernels.cpp)
target_link_libraries(tie_bench PRIVATE tie::kernels tie_bench_support)
