# What the CLI shares with the other front end, the Python module (python/): the JSON documents
# (json_document.hpp) and the assembly of a `tie plan` run (plan_request.hpp).
add_library(tie_frontend STATIC json_document.cpp plan_request.cpp)
target_include_directories(tie_frontend PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tie_frontend PUBLIC tie::engine tie::planners nlohmann_json::nlohmann_json)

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
  cmd_bound.cpp
  strategy_flags.cpp
  cmd_study.cpp
  atomic_file.cpp
  study/study_config.cpp
  study/json_fields.cpp
  option_values.cpp
  study/sha256.cpp
  study/trial_record.cpp
  study/run_trial.cpp
  study/study_outputs.cpp
  study/study_header.cpp
  study/record_check.cpp
  study/study_store.cpp
  study/study_lock.cpp
  study/progress_line.cpp
  study/local_executor.cpp
  subprocess.cpp
  study/slurm_commands.cpp
  study/slurm_folder.cpp
  study/batch_scripts.cpp
  study/slurm_executor.cpp
)
target_link_libraries(tie PRIVATE tie_frontend tie::engine tie::kernels tie::planners tie::ompl CLI11::CLI11
                                  nlohmann_json::nlohmann_json)
# Where `tie plan --plot` finds its plotting script (TIE_TOOLS_DIR in the environment overrides).
target_compile_definitions(tie PRIVATE TIE_TOOLS_DIR="${PROJECT_SOURCE_DIR}/tools")
# Where `tie study --problems NAME` finds the shipped problems (TIE_PROBLEMS_DIR overrides).
target_compile_definitions(tie PRIVATE TIE_PROBLEMS_DIR="${PROJECT_SOURCE_DIR}/problems")
