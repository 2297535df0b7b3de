include(GoogleTest)

# One executable per test file, so that each concept's tests build and fail on their own.
function(tie_add_test name)
  add_executable(${name} ${name}.cpp ${ARGN})
  target_link_libraries(${name} PRIVATE tie::engine GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    TIE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    TIE_BINARY="$<TARGET_FILE:tie>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

tie_add_test(test_problem_file)
# The YAML reading layer on its own; yaml-cpp for one exception type its wrapper must convert.
tie_add_test(test_yaml_reader)
target_link_libraries(test_yaml_reader PRIVATE yaml-cpp)
tie_add_test(test_reach_soundness)
tie_add_test(test_single_integrator)
tie_add_test(test_vertex_inclusion)
tie_add_test(test_ball_sampler)
tie_add_test(test_time_informed_sampler)
tie_add_test(test_fused_proposals)
tie_add_test(test_uniform_sampler)
tie_add_test(test_tightness)
tie_add_test(test_cli)
tie_add_test(test_planner)
target_link_libraries(test_planner PRIVATE tie::planners)
# The planner's private neighbour index (planners/src/point_index.hpp) against brute force.
tie_add_test(test_point_index)
target_include_directories(test_point_index PRIVATE ${PROJECT_SOURCE_DIR}/planners/src)
target_link_libraries(test_point_index PRIVATE nanoflann::nanoflann)
tie_add_test(test_plan_setup)
target_link_libraries(test_plan_setup PRIVATE tie::planners)
# Spatial workspaces: the planner's FCL check against hand-computed cases, FCL itself and the
# separating-axis oracle of the plan tests.
tie_add_test(test_workspace_collision)
target_link_libraries(test_workspace_collision PRIVATE tie::planners fcl)
# The limits at the library boundary: ReachLibrary::build, BatchSST / PlanSetup, Alg. 2's grid.
tie_add_test(test_library_limits)
target_link_libraries(test_library_limits PRIVATE tie::planners tie::kernels)
add_dependencies(test_cli tie)
target_link_libraries(test_cli PRIVATE nlohmann_json::nlohmann_json)
# The limits of every input (numbers, problem sizes, magnitudes) and the shell-free plot.
tie_add_test(test_cli_limits)
add_dependencies(test_cli_limits tie)
# Mutated problem and points files through reach/plan/sample/inside: exit 0 or 2 only, no crash,
# hang or memory blow-up (tools/mutation_check.py; `--count 1500` is the full run of issue 12).
# (Under AddressSanitizer, whose shadow memory needs terabytes of address space, the memory limit
# is ASan's resident-memory limit instead of RLIMIT_AS.)
set(_tie_mutation_asan "")
if(TIE_SANITIZE MATCHES "address")
  set(_tie_mutation_asan --asan)
endif()
add_test(NAME mutation_check
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/mutation_check.py
                 --tie $<TARGET_FILE:tie> --count 60 --jobs 2 ${_tie_mutation_asan})
set_tests_properties(mutation_check PROPERTIES LABELS mutation_check TIMEOUT 900)

# Batched kernels (kernels/): same answers as the engine's scalar reference, deterministic, for
# every vector ISA the CPU supports; the batch views' checks; the choice of the ISA; the uniform
# sampler's default proposal and guard. With
# bench/support's realistic workloads and its ISA sweep.
foreach(_tie_kernel_test test_kernels_inclusion test_kernels_sampler test_kernels_membership
        test_kernels_determinism test_kernels_batch test_kernels_sampler_options test_kernels_isa
        test_kernels_uniform_sampler)
  tie_add_test(${_tie_kernel_test})
  target_link_libraries(${_tie_kernel_test} PRIVATE tie::kernels tie_bench_support)
endforeach()

# tie study end to end (child processes, OMPL logs through ompl_benchmark_statistics, resume).
tie_add_test(test_study)
add_dependencies(test_study tie)
target_link_libraries(test_study PRIVATE nlohmann_json::nlohmann_json)
# Study folders that cannot lie: records checked against the study's header, --rebuild,
# --verify, names and numbers refused before anything is written.
tie_add_test(test_study_folder)
add_dependencies(test_study_folder tie)
target_link_libraries(test_study_folder PRIVATE nlohmann_json::nlohmann_json)
# The readers of the study's own JSON files on inputs found by fuzz/study_files_fuzzer.cpp.
tie_add_test(test_study_files ${PROJECT_SOURCE_DIR}/tools/tie/study/json_fields.cpp
             ${PROJECT_SOURCE_DIR}/tools/tie/study/trial_record.cpp)
target_include_directories(test_study_files PRIVATE ${PROJECT_SOURCE_DIR}/tools/tie)
target_link_libraries(test_study_files PRIVATE nlohmann_json::nlohmann_json)
# The Slurm executor (skipped, with the reason, when no Slurm is reachable; CI brings up a
# single-node cluster with tools/ci/slurm_up.sh first).
tie_add_test(test_study_slurm)
add_dependencies(test_study_slurm tie)
target_link_libraries(test_study_slurm PRIVATE nlohmann_json::nlohmann_json)

# The batched kernels make no heap allocation per call (docs/api.md): malloc calls counted.
tie_add_test(test_kernels_allocation)
target_link_libraries(test_kernels_allocation PRIVATE tie::kernels tie_bench_support)

# The installed package: cmake --install into a fresh prefix, examples/consumer configured, built
# and run against it, and the installed `tie` with its problems and scripts (tools/test_consumer.sh).
add_test(NAME install_consumer
         COMMAND bash ${PROJECT_SOURCE_DIR}/tools/test_consumer.sh ${PROJECT_BINARY_DIR})
set_tests_properties(install_consumer PROPERTIES TIMEOUT 900)
# The layers of docs/architecture.md: no include crosses one the wrong way.
add_test(NAME layers COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/check_layers.py)
# docs/api.md quotes compiled sources only: every code block equals its doc:begin/doc:end region.
add_test(NAME docs_api_snippets
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/check_api_doc.py
                 ${PROJECT_SOURCE_DIR}/docs/api.md)

# OMPL adapters (adapters/ompl/): TimeInformedSST on a user's own OMPL control problem.
tie_add_test(test_ompl_adapters)
target_link_libraries(test_ompl_adapters PRIVATE tie::ompl)

# The Python package (tests/python, pytest): against the CLI bit for bit, the error messages, the
# GIL and Ctrl-C. One CTest test per file; the timing one runs alone.
if(TIE_BUILD_PYTHON)
  foreach(_tie_py problem library plan concurrency)
    add_test(NAME python_${_tie_py}
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                     ${CMAKE_CURRENT_SOURCE_DIR}/python/test_${_tie_py}.py)
    set_tests_properties(python_${_tie_py} PROPERTIES
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;TIE_CLI=$<TARGET_FILE:tie>;PYTHONDONTWRITEBYTECODE=1"
      TIMEOUT 600)
  endforeach()
  set_tests_properties(python_concurrency PROPERTIES RUN_SERIAL ON)
endif()
