# study: `tie study`'s runner as a library: the study's configuration and header, the trial records
# and the folder that stores them, the local and Slurm executors, the outputs (results.csv, OMPL
# benchmark logs). The CLI, the tests and the fuzzers link it. Depends on frontend and below.
find_package(OpenSSL REQUIRED)  # SHA-256 of problem files (libcrypto)
tie_add_library(study
  src/study_config.cpp
  src/json_fields.cpp
  src/trial_record.cpp
  src/run_trial.cpp
  src/study_outputs.cpp
  src/study_header.cpp
  src/record_check.cpp
  src/study_folder.cpp
  src/study_store.cpp
  src/study_problems.cpp
  src/study_lock.cpp
  src/progress_line.cpp
  src/local_executor.cpp
  src/slurm_commands.cpp
  src/slurm_folder.cpp
  src/batch_scripts.cpp
  src/slurm_executor.cpp
  src/sha256.cpp
)
target_link_libraries(tie_study PUBLIC tie::frontend tie::engine tie::planners
                                 nlohmann_json::nlohmann_json
                      PRIVATE tie::kernels tie::ompl OpenSSL::Crypto)
