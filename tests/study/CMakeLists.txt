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
# The study folder as a format with an owner: foreign folders, links, FIFOs and devices refused;
# problem files, names, starts and goals checked before anything is written.
tie_add_test(test_study_format)
add_dependencies(test_study_format tie)
target_link_libraries(test_study_format PRIVATE nlohmann_json::nlohmann_json)
# Fault injection for the study folder: SIGKILL at random points in a loop of 50, links, FIFOs,
# /dev/zero, foreign files; no record lost or doubled, results.csv always the records' rows
# (about 20 s on 2 cores).
add_test(NAME study_fault_injection
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/fault_injection.py
                 --tie $<TARGET_FILE:tie> --loops 50 --budget 60)
set_tests_properties(study_fault_injection PROPERTIES TIMEOUT 180)
