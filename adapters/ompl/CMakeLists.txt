# adapters/ompl: tie as seen from OMPL (and OMPL's planners run on tie problems). Its own target,
# so that users of the core libraries need no OMPL headers. Depends on engine, planners, OMPL.
add_library(tie_ompl
  src/ompl_problem.cpp
)
add_library(tie::ompl ALIAS tie_ompl)
set_target_properties(tie_ompl PROPERTIES EXPORT_NAME ompl OUTPUT_NAME tie_ompl)
target_include_directories(tie_ompl PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>
  ${OMPL_INCLUDE_DIRS})
target_link_libraries(tie_ompl PUBLIC tie::engine tie::planners ${OMPL_LIBRARIES})
