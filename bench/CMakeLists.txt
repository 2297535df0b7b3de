# Google Benchmark binaries. Speed claims in docs/ come from these, as ratios within one run.
add_executable(tie_bench
  bench_main.cpp
  bench_library_build.cpp
)
target_link_libraries(tie_bench PRIVATE tie::engine benchmark::benchmark)
target_compile_definitions(tie_bench PRIVATE TIE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
