# planners/: BatchSST, PlanSetup, the neighbour index, validity.
tie_add_test(test_planner)
target_link_libraries(test_planner PRIVATE tie::planners)
# The planner's private neighbour index (planners/src/point_index.hpp) against brute force.
tie_add_test(test_point_index)
target_include_directories(test_point_index PRIVATE ${PROJECT_SOURCE_DIR}/planners/src)
target_link_libraries(test_point_index PRIVATE nanoflann::nanoflann)
# A round's own witnesses (planners/src/round_witnesses.hpp): exact offers, work linear in B.
tie_add_test(test_round_witnesses)
target_include_directories(test_round_witnesses PRIVATE ${PROJECT_SOURCE_DIR}/planners/src)
target_link_libraries(test_round_witnesses PRIVATE tie::planners nanoflann::nanoflann)
tie_add_test(test_plan_setup)
target_link_libraries(test_plan_setup PRIVATE tie::planners)
# Spatial workspaces: the planner's FCL check against hand-computed cases, FCL itself and the
# separating-axis oracle of the plan tests.
tie_add_test(test_workspace_collision)
target_link_libraries(test_workspace_collision PRIVATE tie::planners fcl)
# The limits at the library boundary: ReachLibrary::build, BatchSST / PlanSetup, Alg. 2's grid.
tie_add_test(test_library_limits)
target_link_libraries(test_library_limits PRIVATE tie::planners tie::kernels)
# The planner's exact steering and directed controls: valid paths, the lower bound, determinism.
tie_add_test(test_planner_steering)
target_link_libraries(test_planner_steering PRIVATE tie::planners)
# What ends a run besides its budget: the vertex cap, a start in the goal.
tie_add_test(test_planner_budgets)
target_link_libraries(test_planner_budgets PRIVATE tie::planners)
