# The `tie` executable: one subcommand per file (cmd_*.cpp), registered in main.cpp.
add_executable(tie
  main.cpp
  cli_common.cpp
  cmd_reach.cpp
  cmd_sample.cpp
  cmd_inside.cpp
  cmd_tightness.cpp
  cmd_plan.cpp
)
target_link_libraries(tie PRIVATE tie::engine tie::planners CLI11::CLI11 nlohmann_json::nlohmann_json)
# Where `tie plan --plot` finds its plotting script (TIE_TOOLS_DIR in the environment overrides).
target_compile_definitions(tie PRIVATE TIE_TOOLS_DIR="${PROJECT_SOURCE_DIR}/tools")
