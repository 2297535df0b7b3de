# libFuzzer targets (TIE_BUILD_FUZZERS, clang only; tools/ci/fuzz.sh builds and runs them). Each
# reads arbitrary bytes with one of tie's input readers; fuzz/corpus/<target>/ holds its seeds.
# The build is meant to be compiled with -fsanitize=address,undefined (TIE_SANITIZE: CI's ASan
# build, tools/ci/asan_build.sh, which also runs the whole test suite); the targets add
# libFuzzer's main.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "TIE_BUILD_FUZZERS needs clang (libFuzzer); configure with "
                      "-DCMAKE_CXX_COMPILER=clang++-14")
endif()

# libFuzzer's coverage instrumentation (its guidance: a counter per edge and a callback per
# comparison) only in the sources the fuzzed bytes go through: the readers and validation below,
# and the targets' own sources (-fsanitize=fuzzer). Everywhere else it would slow the test suite
# that shares this build several times over (the planner's and kernels' hot loops) and guide
# nothing.
set(_tie_read_sources
  engine/src/problem_file.cpp engine/src/problem_checks.cpp engine/src/problem_workspace3d.cpp
  engine/src/problem.cpp engine/src/yaml_document.cpp engine/src/yaml_reader.cpp
  engine/src/input_reporter.cpp engine/src/text_file.cpp)
list(TRANSFORM _tie_read_sources PREPEND ${PROJECT_SOURCE_DIR}/)
# (Each on its own in a unity build, CI's: a unity batch is compiled with the target's options
# only, so merged into one these sources would lose their coverage instrumentation.)
set_source_files_properties(${_tie_read_sources} TARGET_DIRECTORY tie_engine
                            PROPERTIES COMPILE_OPTIONS -fsanitize=fuzzer-no-link
                                       SKIP_UNITY_BUILD_INCLUSION ON)
set_source_files_properties(${PROJECT_SOURCE_DIR}/planners/src/strategy_registry.cpp
                            TARGET_DIRECTORY tie_planners
                            PROPERTIES COMPILE_OPTIONS -fsanitize=fuzzer-no-link
                                       SKIP_UNITY_BUILD_INCLUSION ON)

function(tie_add_fuzzer name)
  add_executable(${name} ${name}.cpp ${ARGN})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

# The problem-file reader: YAML text -> parse -> validate.
tie_add_fuzzer(problem_file_fuzzer)
target_link_libraries(problem_file_fuzzer PRIVATE tie::engine)

# The points CSV of `tie inside`.
tie_add_fuzzer(points_file_fuzzer ${PROJECT_SOURCE_DIR}/apps/tie/points_file.cpp)
target_include_directories(points_file_fuzzer PRIVATE ${PROJECT_SOURCE_DIR}/apps/tie)
target_link_libraries(points_file_fuzzer PRIVATE tie::engine)

# The study folder's records, header, task list entries and planner configurations.
set(_tie_study ${PROJECT_SOURCE_DIR}/study/src)
tie_add_fuzzer(study_files_fuzzer
  ${_tie_study}/trial_record.cpp
  ${_tie_study}/study_header.cpp
  ${_tie_study}/study_config.cpp
  ${_tie_study}/json_fields.cpp)
target_include_directories(study_files_fuzzer PRIVATE ${PROJECT_SOURCE_DIR}/study/include)
target_link_libraries(study_files_fuzzer PRIVATE tie::planners nlohmann_json::nlohmann_json)
