# `cmake --install`: the four libraries with their headers, the `tie` executable with the scripts
# `tie plan --plot` runs, the shipped problems, and the CMake package (find_package(tie)):
#
#   <prefix>/include/tie/{engine,kernels,planners,ompl}/...
#   <prefix>/lib/libtie_{engine,kernels,planners,ompl}.a
#   <prefix>/lib/cmake/tie/{tieConfig,tieConfigVersion,tieTargets*}.cmake
#   <prefix>/bin/tie
#   <prefix>/share/tie/problems/*.yaml
#   <prefix>/share/tie/scripts/*.py
#
# Exported as tie::engine, tie::kernels, tie::planners, tie::ompl (EXPORT_NAME, tie_add_library).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(TIE_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/tie")
set(TIE_INSTALL_DATADIR "${CMAKE_INSTALL_DATADIR}/tie")

# The libraries are static, so their PRIVATE dependencies (yaml-cpp, FCL, OMPL) are exported as
# $<LINK_ONLY:...> and tieConfig.cmake must find them too. The compile definitions that fix
# Eigen's alignment (engine's PUBLIC EIGEN_MAX_ALIGN_BYTES=16 ...) travel with the targets;
# -march=native and the visibility flags are directory options and stay ours.
install(TARGETS tie_engine tie_kernels tie_planners tie_ompl
  EXPORT tieTargets
  ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}")
install(TARGETS tie RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

# Headers: the include/ trees of the libraries side by side under <prefix>/include (tie_add_library
# exports them as $<INSTALL_INTERFACE:include>).
foreach(_tie_dir engine kernels planners adapters/ompl)
  install(DIRECTORY "${PROJECT_SOURCE_DIR}/${_tie_dir}/include/" DESTINATION include)
endforeach()

install(DIRECTORY "${PROJECT_SOURCE_DIR}/problems/" DESTINATION "${TIE_INSTALL_DATADIR}/problems"
  FILES_MATCHING PATTERN "*.yaml")
install(PROGRAMS
  "${PROJECT_SOURCE_DIR}/scripts/plot_plan.py"
  "${PROJECT_SOURCE_DIR}/scripts/plot_reach.py"
  "${PROJECT_SOURCE_DIR}/scripts/summarize_plan.py"
  "${PROJECT_SOURCE_DIR}/scripts/plot_study.py"
  "${PROJECT_SOURCE_DIR}/scripts/study_report.py"
  "${PROJECT_SOURCE_DIR}/scripts/study_data.py"
  DESTINATION "${TIE_INSTALL_DATADIR}/scripts")
# The installed `tie` finds those scripts relative to its own location, so that a prefix works
# wherever it is moved; the build-tree binary has no such directory and uses TIE_SCRIPTS_DIR.
# TIE_INSTALLED_PROBLEMS_DIR is the same for the installed problems.
file(RELATIVE_PATH _tie_scripts_from_bin "/${CMAKE_INSTALL_BINDIR}" "/${TIE_INSTALL_DATADIR}/scripts")
file(RELATIVE_PATH _tie_problems_from_bin "/${CMAKE_INSTALL_BINDIR}"
     "/${TIE_INSTALL_DATADIR}/problems")
target_compile_definitions(tie_frontend PRIVATE TIE_INSTALLED_SCRIPTS_DIR="${_tie_scripts_from_bin}"
                                       TIE_INSTALLED_PROBLEMS_DIR="${_tie_problems_from_bin}")

install(EXPORT tieTargets
  NAMESPACE tie::
  FILE tieTargets.cmake
  DESTINATION "${TIE_INSTALL_CMAKEDIR}")
configure_package_config_file(
  "${PROJECT_SOURCE_DIR}/cmake/tieConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/tieConfig.cmake"
  INSTALL_DESTINATION "${TIE_INSTALL_CMAKEDIR}")
# 0.x: a minor release may change the API, so only the same minor version is compatible.
write_basic_package_version_file(
  "${PROJECT_BINARY_DIR}/tieConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}"
  COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/tieConfig.cmake" "${PROJECT_BINARY_DIR}/tieConfigVersion.cmake"
  DESTINATION "${TIE_INSTALL_CMAKEDIR}")
