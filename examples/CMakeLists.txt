# Examples built with the project. examples/api/*.cpp are the programs docs/api.md quotes (between
# "doc:begin NAME" / "doc:end NAME" comments; tools/checks/check_api_doc.py, CTest docs_api_snippets, fails
# when a quote differs from its source); each one checks what its section of the document claims
# and runs in CTest. examples/consumer/ is not built here: it is a separate project built against an
# installed tie (tests/apps/install_consumer.sh, CTest install_consumer).
add_executable(api_reach_library api/reach_library.cpp)
target_link_libraries(api_reach_library PRIVATE tie::engine)
add_executable(api_batched_loop api/batched_loop.cpp)
target_link_libraries(api_batched_loop PRIVATE tie::kernels)
add_executable(api_custom_strategy api/custom_strategy.cpp)
target_link_libraries(api_custom_strategy PRIVATE tie::planners tie::kernels)
add_executable(api_ompl_sampler api/ompl_sampler.cpp)
target_link_libraries(api_ompl_sampler PRIVATE tie::ompl)
if(TIE_BUILD_TESTS)
  foreach(_tie_example api_reach_library api_batched_loop api_custom_strategy api_ompl_sampler)
    add_test(NAME example_${_tie_example} COMMAND ${_tie_example})
    set_tests_properties(example_${_tie_example} PROPERTIES TIMEOUT 300)
  endforeach()
endif()

# An example program checked by a Python script: CTest example_NAME runs
# `/usr/bin/python3 NAME_check.py <the program> ARGS...`.
function(tie_checked_example name)
  if(TIE_BUILD_TESTS)
    add_test(NAME example_${name}
             COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/${name}_check.py
                     $<TARGET_FILE:${name}> ${ARGN})
    set_tests_properties(example_${name} PROPERTIES TIMEOUT 300)
  endif()
endfunction()

# How much of the state bounds the time-informed set covers at a cost (docs/planner.md). The check
# confirms the claim made there: toy2d's set covers about half its state bounds at its converged
# cost, quadrotor's a few per cent.
add_executable(tis_coverage tis_coverage.cpp)
target_link_libraries(tis_coverage PRIVATE tie::engine CLI11::CLI11 nlohmann_json::nlohmann_json)
tie_checked_example(tis_coverage ${PROJECT_SOURCE_DIR}/problems)

# The OMPL example (docs/api.md, "Using the OMPL adapters"): a user's own OMPL problem planned with
# tie::ompl_adapter::TimeInformedSST and benchmarked against OMPL's SST for a few seconds; the
# check converts the log with ompl_benchmark_statistics and inspects the database
# (ompl_quadrotor_check.py).
add_executable(ompl_quadrotor ompl_quadrotor.cpp)
target_link_libraries(ompl_quadrotor PRIVATE tie::ompl)
# Its first plan must reach the goal within --plan-time seconds of wall clock: 3 in a Release
# build; a sanitizer build runs about 10x slower.
set(_tie_plan_time 3)
if(TIE_SANITIZE)
  set(_tie_plan_time 30)
endif()
tie_checked_example(ompl_quadrotor ${CMAKE_CURRENT_BINARY_DIR}/ompl_quadrotor_check
                    --plan-time ${_tie_plan_time})

# The tests that run OMPL's own control::SST carry the label ompl_sst: CI's ASan job runs them with
# the slow unwinder, so that its leak suppression (tools/ci/lsan.supp) can see the OMPL frames.
if(TIE_BUILD_TESTS)
  set_tests_properties(example_api_ompl_sampler example_ompl_quadrotor PROPERTIES LABELS ompl_sst)
endif()

# The Python examples (examples/python, docs/python.md), run against the build tree's package.
if(TIE_BUILD_PYTHON AND TIE_BUILD_TESTS)
  add_test(NAME example_python_custom_system
           COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/custom_system.py)
  add_test(NAME example_python_fallback_study
           COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/fallback_study.py
                   --out ${CMAKE_CURRENT_BINARY_DIR}/fallback_study.png --count 20000)
  set_tests_properties(example_python_custom_system example_python_fallback_study PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1"
    TIMEOUT 600)
endif()
