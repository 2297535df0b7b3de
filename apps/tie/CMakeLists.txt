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
  strategy_flags.cpp
  cmd_study.cpp
)
target_link_libraries(tie PRIVATE tie::study tie::frontend tie::engine tie::kernels tie::planners
                                  tie::ompl CLI11::CLI11 nlohmann_json::nlohmann_json)
# Where `tie plan --plot` finds its plotting script (TIE_SCRIPTS_DIR in the environment overrides).
target_compile_definitions(tie PRIVATE TIE_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts")
# Where `tie study --problems NAME` finds the shipped problems (TIE_PROBLEMS_DIR overrides).
target_compile_definitions(tie PRIVATE TIE_PROBLEMS_DIR="${PROJECT_SOURCE_DIR}/problems")
