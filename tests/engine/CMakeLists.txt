# engine/: problem files, the reachability library, the scalar Alg. 1 and Alg. 2.
tie_add_test(test_problem_file)
# The YAML reading layer on its own; yaml-cpp for one exception type its wrapper must convert.
tie_add_test(test_yaml_reader)
target_link_libraries(test_yaml_reader PRIVATE yaml-cpp)
tie_add_test(test_reach_soundness)
tie_add_test(test_single_integrator)
tie_add_test(test_vertex_inclusion)
tie_add_test(test_ball_sampler)
tie_add_test(test_time_informed_sampler)
tie_add_test(test_fused_proposals)
tie_add_test(test_uniform_sampler)
tie_add_test(test_tightness)
tie_add_test(test_shipped_problems)
tie_add_test(test_problem_file_mutations)
# ZOH steering and the minimum-time bounds (docs/steering.md); GLPK (GPL, test-only) is the
# independent LP reference of the brute-force comparisons.
tie_add_test(test_zoh_steering)
target_link_libraries(test_zoh_steering PRIVATE glpk)
