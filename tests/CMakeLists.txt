include(GoogleTest)

# The tests mirror the layers (docs/architecture.md): tests/<layer>/ holds the tests of that
# folder, tests/support/ the helpers several layers share. One executable per test file, so that
# each concept's tests build and fail on their own.
function(tie_add_test name)
  add_executable(${name} ${name}.cpp ${ARGN})
  target_link_libraries(${name} PRIVATE tie::engine GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  # Every test binary in <build>/tests, whatever its layer, for the CI jobs that run them by name.
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    TIE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    TIE_BINARY="$<TARGET_FILE:tie>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

add_subdirectory(engine)
add_subdirectory(kernels)
add_subdirectory(planners)
add_subdirectory(adapters)
add_subdirectory(study)
add_subdirectory(apps)
add_subdirectory(python)
