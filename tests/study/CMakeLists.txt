# study/: `tie study` end to end (child processes, OMPL logs through ompl_benchmark_statistics,
# resume).
tie_add_test(test_study)
add_dependencies(test_study tie)
target_link_libraries(test_study PRIVATE nlohmann_json::nlohmann_json)
# Study folders that cannot lie: records checked against the study's header, --rebuild,
# --verify, names and numbers refused before anything is written.
tie_add_test(test_study_folder)
add_dependencies(test_study_folder tie)
target_link_libraries(test_study_folder PRIVATE nlohmann_json::nlohmann_json)
# The readers of the study's own JSON files on inputs found by fuzz/study_files_fuzzer.cpp.
tie_add_test(test_study_files)
target_link_libraries(test_study_files PRIVATE tie::study nlohmann_json::nlohmann_json)
# The Slurm executor (skipped, with the reason, when no Slurm is reachable; CI brings up a
# single-node cluster with tools/ci/slurm_up.sh first).
tie_add_test(test_study_slurm)
add_dependencies(test_study_slurm tie)
target_link_libraries(test_study_slurm PRIVATE nlohmann_json::nlohmann_json)
