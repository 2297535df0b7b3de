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
)
target_link_libraries(tie_frontend PUBLIC tie::engine tie::planners nlohmann_json::nlohmann_json)
