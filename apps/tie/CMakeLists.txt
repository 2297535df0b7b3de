# The `tie` executable: one subcommand per file (cmd_*.cpp), registered in main.cpp.
add_executable(tie
  main.cpp
  cli_common.cpp
  cmd_reach.cpp
  cmd_sample.cpp
  cmd_inside.cpp
  points_file.cpp
  cmd_tightness.cpp
  cmd_plan.cpp
  plan_outputs.cpp
  interrupt.cpp
  cmd_bound.cpp
  strategy_flags.cpp
  cmd_study.cpp
)
target_link_libraries(tie PRIVATE tie::study tie::frontend tie::engine tie::kernels tie::planners
                                  tie::ompl CLI11::CLI11 nlohmann_json::nlohmann_json)
