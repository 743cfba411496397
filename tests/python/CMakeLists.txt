# The Python module's tests (python/): pytest (python3-pytest) under Debian's python3, with
# the build tree's package on PYTHONPATH and the CLI of the same build to compare with.
if(NOT TARGET monopod_python OR NOT TARGET monopod_cli)
  return()
endif()
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest, numpy" RESULT_VARIABLE no_pytest OUTPUT_QUIET ERROR_QUIET)
if(no_pytest)
  message(WARNING "tests/python: ${Python3_EXECUTABLE} has no pytest or numpy (apt-get install python3-pytest "
                  "python3-numpy): the Python module's tests are not registered")
  return()
endif()
set(env "PYTHONPATH=${CMAKE_BINARY_DIR}/python" "PYTHONDONTWRITEBYTECODE=1" "MONOPOD_CLI=$<TARGET_FILE:monopod_cli>")
add_test(NAME python:module
         COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_module.py
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(python:module PROPERTIES LABELS unit ENVIRONMENT "${env}")
# The example parameter study runs and draws its figure (examples/python/).
add_test(NAME python:example_parameter_study
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/parameter_study.py
                 ${CMAKE_CURRENT_BINARY_DIR}/parameter_study.png
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(python:example_parameter_study PROPERTIES LABELS scenario ENVIRONMENT "${env}"
                     PASS_REGULAR_EXPRESSION "figure: .*parameter_study.png")
