# Google Benchmark binaries. Speed claims in docs/ come from these, as ratios within one run.
add_executable(tie_bench
  bench_main.cpp
  bench_library_build.cpp
  bench_planner.cpp
  bench_steering.cpp
)
target_link_libraries(tie_bench PRIVATE tie::engine tie::planners tie::ompl benchmark::benchmark)
target_compile_definitions(tie_bench PRIVATE TIE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Batched kernels vs the scalar reference (bench_kernels.cpp, docs/performance.md).
target_sources(tie_bench PRIVATE bench_kernels.cpp)
target_link_libraries(tie_bench PRIVATE tie::kernels tie_bench_support)

# The Python module against the same C++ calls (bench_python.cpp, docs/python.md): an embedded
# interpreter imports the module from the build tree.
if(TIE_BUILD_PYTHON)
  add_executable(tie_bench_python bench_python.cpp)
  target_link_libraries(tie_bench_python PRIVATE tie::kernels benchmark::benchmark pybind11::embed)
  target_compile_definitions(tie_bench_python PRIVATE TIE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                      TIE_PYTHON_DIR="${PROJECT_BINARY_DIR}/python")
  add_dependencies(tie_bench_python tie_python)
endif()
