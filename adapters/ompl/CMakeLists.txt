# adapters/ompl: tie as seen from OMPL (and OMPL's planners run on tie problems). Its own target,
# so that users of the core libraries need no OMPL headers. Depends on engine, planners, OMPL.
tie_add_library(ompl
  src/ompl_problem.cpp
  src/solution_report.cpp
  src/space_conversions.cpp
  src/time_informed_sst.cpp
  src/time_informed_state_sampler.cpp
)
target_include_directories(tie_ompl PUBLIC ${OMPL_INCLUDE_DIRS})
target_link_libraries(tie_ompl PUBLIC tie::engine tie::planners ${OMPL_LIBRARIES})
