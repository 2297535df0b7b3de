# apps/tie: the `tie` executable, its subcommands, exit statuses and messages.
tie_add_test(test_cli)
add_dependencies(test_cli tie)
target_link_libraries(test_cli PRIVATE nlohmann_json::nlohmann_json)
# tie bound end to end.
tie_add_test(test_cli_bound)
add_dependencies(test_cli_bound tie)
target_link_libraries(test_cli_bound PRIVATE nlohmann_json::nlohmann_json)
# The limits of every input (numbers, problem sizes, magnitudes) and the shell-free plot.
tie_add_test(test_cli_limits)
add_dependencies(test_cli_limits tie)
# What tie writes and when: output paths, full stdout, signals, --version, --help, costs.
tie_add_test(test_cli_outputs)
add_dependencies(test_cli_outputs tie)
target_link_libraries(test_cli_outputs PRIVATE tie::frontend nlohmann_json::nlohmann_json)
# The same on a file system that fills up while tie writes (a tmpfs of its own; needs root).
tie_add_test(test_cli_full_disk)
add_dependencies(test_cli_full_disk tie)
target_link_libraries(test_cli_full_disk PRIVATE nlohmann_json::nlohmann_json)
# Mutated problem and points files through reach/plan/sample/inside: exit 0 or 2 only, no crash,
# hang or memory blow-up (mutation_check.py; `--count 1500` is the full run).
# (Under AddressSanitizer, whose shadow memory needs terabytes of address space, the memory limit
# is ASan's resident-memory limit instead of RLIMIT_AS.)
set(_tie_mutation_asan "")
if(TIE_SANITIZE MATCHES "address")
  set(_tie_mutation_asan --asan)
endif()
add_test(NAME mutation_check
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/mutation_check.py
                 --tie $<TARGET_FILE:tie> --count 60 --jobs 2 ${_tie_mutation_asan})
set_tests_properties(mutation_check PROPERTIES LABELS mutation_check TIMEOUT 900)

# The installed package: cmake --install into a fresh prefix, examples/consumer configured, built
# and run against it, and the installed `tie` with its problems and scripts.
add_test(NAME install_consumer
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer.sh ${PROJECT_BINARY_DIR})
set_tests_properties(install_consumer PROPERTIES TIMEOUT 900)
# The layers of docs/architecture.md: no include (or Python import) crosses one the wrong way.
add_test(NAME layers COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/checks/check_layers.py)
# No source file over 600 lines, no issue numbers in comments (tools/checks/check_house_rules.py).
add_test(NAME house_rules COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/checks/check_house_rules.py)
# docs/architecture.md names only files and functions that exist (tools/checks/check_architecture_doc.py).
add_test(NAME docs_architecture
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/checks/check_architecture_doc.py
                 ${PROJECT_SOURCE_DIR}/docs/architecture.md)
# docs/api.md quotes compiled sources only: every code block equals its doc:begin/doc:end region.
add_test(NAME docs_api_snippets
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/checks/check_api_doc.py
                 ${PROJECT_SOURCE_DIR}/docs/api.md)
# The measurement patches under tools/perf/ (docs/performance.md quotes their output) still apply.
find_program(TIE_GIT git)
if(TIE_GIT)
  file(GLOB _tie_perf_patches ${PROJECT_SOURCE_DIR}/tools/perf/*.patch)
  add_test(NAME perf_patches_apply COMMAND ${TIE_GIT} apply --check ${_tie_perf_patches}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()
# One table of limits: no front end writes a limit of its own (tools/checks/check_limits.py).
add_test(NAME limits_table COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/checks/check_limits.py)
# docs/cli.md and `tie --help` agree: every option of every subcommand is documented under its
# subcommand, and every documented option exists (check_cli_doc.py).
add_test(NAME cli_doc
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_cli_doc.py $<TARGET_FILE:tie>
                 ${PROJECT_SOURCE_DIR}/docs/cli.md)
# The public benchmarks of problems/benchmarks/ (docs/benchmarks.md): scripts/import_benchmarks.py
# run into a temporary folder reproduces them byte for byte (skipped where the published data is
# not next to the clone), and every file carries its source's licence and passes `tie bound`.
set(TIE_BENCHMARK_SOURCE "${PROJECT_SOURCE_DIR}/../shared/benchmarks"
    CACHE PATH "The published benchmark data that scripts/import_benchmarks.py reads")
add_test(NAME benchmark_import
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_benchmark_import.py reproduce
                 --source ${TIE_BENCHMARK_SOURCE})
set_tests_properties(benchmark_import PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
add_test(NAME benchmark_files
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_benchmark_import.py files
                 --tie $<TARGET_FILE:tie>)
set_tests_properties(benchmark_files PROPERTIES TIMEOUT 120)
