# planners: the batch-aware SST and its exploration strategies, FCL collision checking.
# Depends on engine (and kernels for batched calls).
tie_add_library(planners
  src/search_tree.cpp
  src/propagator.cpp
  src/workspace_collision.cpp
  src/problem_validity_checker.cpp
  src/strategies.cpp
  src/batch_sst.cpp
  src/plan_clock.cpp
)
# OMPL (its GNAT nearest-neighbour structure) is used in sources only: our headers do not need it.
target_include_directories(tie_planners PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(tie_planners PUBLIC tie::engine tie::kernels TBB::tbb PRIVATE fcl ${OMPL_LIBRARIES})
