# The `tie` executable: one subcommand per file (cmd_*.cpp), registered in main.cpp.
add_executable(tie
  main.cpp
  cli_common.cpp
  cmd_reach.cpp
  cmd_sample.cpp
  cmd_inside.cpp
  cmd_tightness.cpp
)
target_link_libraries(tie PRIVATE tie::engine CLI11::CLI11 nlohmann_json::nlohmann_json)
