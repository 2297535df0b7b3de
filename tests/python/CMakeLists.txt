# The Python package (pytest): against the CLI bit for bit, the error messages, the GIL and
# Ctrl-C. One CTest test per file; the timing one runs alone.
if(TIE_BUILD_PYTHON)
  foreach(_tie_py problem library plan concurrency)
    add_test(NAME python_${_tie_py}
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                     ${CMAKE_CURRENT_SOURCE_DIR}/test_${_tie_py}.py)
    set_tests_properties(python_${_tie_py} PROPERTIES
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;TIE_CLI=$<TARGET_FILE:tie>;PYTHONDONTWRITEBYTECODE=1"
      TIMEOUT 600)
  endforeach()
  set_tests_properties(python_concurrency PROPERTIES RUN_SERIAL ON)
endif()
