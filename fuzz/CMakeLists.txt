# libFuzzer targets (TIE_BUILD_FUZZERS, clang only; tools/ci/fuzz.sh builds and runs them). Each
# reads arbitrary bytes with one of tie's input readers; fuzz/corpus/<target>/ holds its seeds.
# The whole build is meant to be compiled with -fsanitize=address,undefined,fuzzer-no-link
# (TIE_SANITIZE), so that the libraries are instrumented for coverage and errors too; the targets
# add libFuzzer's main.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "TIE_BUILD_FUZZERS needs clang (libFuzzer); configure with "
                      "-DCMAKE_CXX_COMPILER=clang++-14")
endif()

function(tie_add_fuzzer name)
  add_executable(${name} ${name}.cpp ${ARGN})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

# The problem-file reader: YAML text -> parse -> validate.
tie_add_fuzzer(problem_file_fuzzer)
target_link_libraries(problem_file_fuzzer PRIVATE tie::engine)

# The points CSV of `tie inside`.
tie_add_fuzzer(points_file_fuzzer ${PROJECT_SOURCE_DIR}/tools/tie/points_file.cpp)
target_include_directories(points_file_fuzzer PRIVATE ${PROJECT_SOURCE_DIR}/tools/tie)
target_link_libraries(points_file_fuzzer PRIVATE tie::engine)

# The study folder's records, header, task list entries and planner configurations.
set(_tie_study ${PROJECT_SOURCE_DIR}/tools/tie/study)
tie_add_fuzzer(study_files_fuzzer
  ${_tie_study}/trial_record.cpp
  ${_tie_study}/study_header.cpp
  ${_tie_study}/study_config.cpp
  ${_tie_study}/json_fields.cpp)
target_include_directories(study_files_fuzzer PRIVATE ${PROJECT_SOURCE_DIR}/tools/tie)
target_link_libraries(study_files_fuzzer PRIVATE tie::planners nlohmann_json::nlohmann_json)
