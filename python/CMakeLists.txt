# The `tie` Python package (docs/python.md): the native module tie._tie (pybind11) over the same
# libraries as the CLI, and python/tie/*.py. Built into <build>/python/tie, so that
# `PYTHONPATH=<build>/python /usr/bin/python3 -c "import tie"` works; installed into
# <prefix>/${TIE_PYTHON_INSTALL_DIR}/tie.
# NO_EXTRAS: no link-time optimisation (the libraries it links are not LTO objects, and GCC 12's
# LTO pass reports false -Wstringop-overflow warnings) and no stripping.
pybind11_add_module(tie_python MODULE NO_EXTRAS
  src/module.cpp
  src/errors.cpp
  src/arguments.cpp
  src/problem_binding.cpp
  src/library_binding.cpp
  src/plan_binding.cpp
)
target_link_libraries(tie_python PRIVATE tie_frontend tie::engine tie::kernels tie::planners
                                         yaml-cpp)
set(TIE_PYTHON_PACKAGE_DIR "${PROJECT_BINARY_DIR}/python/tie")
set_target_properties(tie_python PROPERTIES
  OUTPUT_NAME _tie
  LIBRARY_OUTPUT_DIRECTORY "${TIE_PYTHON_PACKAGE_DIR}")

# The package's Python files next to the module, refreshed at every build.
set(_tie_python_files __init__.py _plan.py)
foreach(_tie_file ${_tie_python_files})
  add_custom_command(
    OUTPUT "${TIE_PYTHON_PACKAGE_DIR}/${_tie_file}"
    COMMAND ${CMAKE_COMMAND} -E copy "${CMAKE_CURRENT_SOURCE_DIR}/tie/${_tie_file}"
            "${TIE_PYTHON_PACKAGE_DIR}/${_tie_file}"
    DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/tie/${_tie_file}")
  list(APPEND _tie_python_outputs "${TIE_PYTHON_PACKAGE_DIR}/${_tie_file}")
endforeach()
add_custom_target(tie_python_files ALL DEPENDS ${_tie_python_outputs})
add_dependencies(tie_python tie_python_files)

# Debian's python looks in <prefix>/lib/python3.X/dist-packages for prefix /usr/local (the
# default), so an install there imports without PYTHONPATH.
set(TIE_PYTHON_INSTALL_DIR
    "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where `cmake --install` puts the tie package, relative to the prefix")
install(TARGETS tie_python LIBRARY DESTINATION "${TIE_PYTHON_INSTALL_DIR}/tie")
list(TRANSFORM _tie_python_files PREPEND "${CMAKE_CURRENT_SOURCE_DIR}/tie/")
install(FILES ${_tie_python_files} DESTINATION "${TIE_PYTHON_INSTALL_DIR}/tie")
