# planners: the batch-aware SST and its exploration strategies, FCL collision checking.
# Depends on engine (and kernels for batched calls).
add_library(tie_planners
  src/search_tree.cpp
  src/propagator.cpp
  src/workspace_collision.cpp
  src/problem_validity_checker.cpp
  src/strategies.cpp
  src/batch_sst.cpp
)
add_library(tie::planners ALIAS tie_planners)
set_target_properties(tie_planners PROPERTIES EXPORT_NAME planners OUTPUT_NAME tie_planners)
target_include_directories(tie_planners PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>
  ${OMPL_INCLUDE_DIRS})
target_link_libraries(tie_planners PUBLIC tie::engine tie::kernels TBB::tbb PRIVATE fcl ${OMPL_LIBRARIES})
