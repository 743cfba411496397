# The API reference: `cmake --build build --target docs` runs doxygen (Debian: apt-get install
# doxygen) over the public headers with docs/Doxyfile.in and writes build/docs/html/index.html,
# its warnings to build/docs/warnings.log. Not part of the default build. With the tests, the
# test docs:no_warnings (label unit) runs it and fails on any warning.
find_package(Doxygen QUIET)
find_program(MONOPOD_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(MONOPOD_PYTHON3 python3)
set(MONOPOD_DOCS_DIR ${PROJECT_BINARY_DIR}/docs)
if(DOXYGEN_FOUND AND MONOPOD_PYTHON3)
  configure_file(${PROJECT_SOURCE_DIR}/docs/Doxyfile.in ${MONOPOD_DOCS_DIR}/Doxyfile @ONLY)
  add_custom_target(docs
    COMMAND ${DOXYGEN_EXECUTABLE} ${MONOPOD_DOCS_DIR}/Doxyfile
    COMMAND ${CMAKE_COMMAND} -E echo "docs: ${MONOPOD_DOCS_DIR}/html/index.html (warnings: ${MONOPOD_DOCS_DIR}/warnings.log)"
    WORKING_DIRECTORY ${MONOPOD_DOCS_DIR}
    COMMENT "Generating the API reference with doxygen"
    VERBATIM)
  if(MONOPOD_BUILD_TESTS AND NOT MONOPOD_SANITIZE)  # once, in the Release build
    add_test(NAME docs:no_warnings
             COMMAND ${CMAKE_COMMAND} -DDOXYGEN=${DOXYGEN_EXECUTABLE} -DDOXYFILE=${MONOPOD_DOCS_DIR}/Doxyfile
                     -DLOG=${MONOPOD_DOCS_DIR}/warnings.log -P ${PROJECT_SOURCE_DIR}/cmake/MonopodDocsCheck.cmake
             WORKING_DIRECTORY ${MONOPOD_DOCS_DIR})
    set_tests_properties(docs:no_warnings PROPERTIES LABELS unit)
  endif()
else()
  add_custom_target(docs
    COMMAND ${CMAKE_COMMAND} -E echo "docs: doxygen not found; install it (apt-get install doxygen, or bash scripts/install-deps.sh) and re-run cmake"
    VERBATIM)
endif()
