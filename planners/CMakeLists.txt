# planners: the batch-aware SST, its exploration strategies and their registry, PlanSetup, FCL
# collision checking, nanoflann's k-d tree for nearest neighbours. Depends on engine; the kernels,
# oneTBB, FCL and nanoflann are used in sources only, so users of the public headers need none of
# their headers.
tie_add_library(planners
  src/search_tree.cpp
  src/propagator.cpp
  src/workspace_collision.cpp
  src/problem_validity_checker.cpp
  src/problem_preflight.cpp
  src/uniform_sampling.cpp
  src/kernel_library.cpp
  src/time_informed_sampling.cpp
  src/time_informed_inclusion.cpp
  src/strategy_options.cpp
  src/strategy_registry.cpp
  src/plan_setup.cpp
  src/batch_sst.cpp
  src/sst_steering.cpp
  src/path_steering.cpp
  src/plan_clock.cpp
)
target_link_libraries(tie_planners PUBLIC tie::engine PRIVATE tie::kernels TBB::tbb fcl
                                                          $<BUILD_INTERFACE:nanoflann::nanoflann>)
