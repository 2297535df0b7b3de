# frontend: what every front end (the `tie` CLI, the Python module, the study runner) shares: the
# JSON documents, the assembly of a `tie plan` run from its arguments, strict option values,
# atomic file writes, child processes, and reading input files. Depends on engine and planners.
tie_add_library(frontend
  src/json_document.cpp
  src/plan_request.cpp
  src/option_values.cpp
  src/atomic_file.cpp
  src/subprocess.cpp
  src/input_files.cpp
  src/version.cpp
)
target_link_libraries(tie_frontend PUBLIC tie::engine tie::planners nlohmann_json::nlohmann_json)
# Where a build-tree front end finds the plotting scripts and the shipped problems
# (TIE_SCRIPTS_DIR and TIE_PROBLEMS_DIR in the environment override; cmake/TieInstall.cmake adds
# where an installed `tie` finds them).
target_compile_definitions(tie_frontend PRIVATE TIE_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts"
                                                TIE_PROBLEMS_DIR="${PROJECT_SOURCE_DIR}/problems")
# The version for `tie --version` (src/version.cpp).
target_compile_definitions(tie_frontend PRIVATE TIE_VERSION="${PROJECT_VERSION}")
