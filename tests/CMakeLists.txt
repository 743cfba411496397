find_package(doctest REQUIRED)
include(doctest)
include(MonopodMujoco)

# One doctest main for every test binary; it also installs the counting global
# operator new/delete that monopod::testing::AllocationGuard reads.
add_library(monopod_test_main STATIC support/test_main.cpp)
target_link_libraries(monopod_test_main PUBLIC monopod::monopod doctest::doctest monopod_warnings)
# Tests reach the scenarios as <scenarios/NAME/simulation.hpp>, and link the folder's
# simulation library (tests/scenario), not the scenarios library.
target_include_directories(monopod_test_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})

# The kinds of doctest binaries this build makes (all by default). scripts/test.sh builds
# each kind once: the unit and fault tests under the sanitizers, the others in Release.
set(MONOPOD_TEST_LABELS "unit;alloc;crosscheck;scenario;fault;soak" CACHE STRING
    "the doctest labels whose binaries are built (a subset of unit;alloc;crosscheck;scenario;fault;soak)")
foreach(label IN LISTS MONOPOD_TEST_LABELS)
  if(NOT label MATCHES "^(unit|alloc|crosscheck|scenario|fault|soak)$")
    message(FATAL_ERROR "MONOPOD_TEST_LABELS: '${label}' should be one of unit, alloc, crosscheck, scenario, fault, soak")
  endif()
endforeach()

# The allocation tests arm Eigen's run-time malloc check with assertions on
# (support/eigen_no_malloc.hpp); their precompiled header is built the same way.
set(MONOPOD_ALLOC_TEST_OPTIONS -UNDEBUG -DEIGEN_RUNTIME_NO_MALLOC)

# monopod_test(NAME name SOURCES a.cpp ... LABEL unit|alloc|crosscheck|scenario|fault|soak [LIBS ...])
# Builds one doctest binary (a family's tests of one label: few, larger binaries link and
# discover faster than one per file) and registers each of its TEST_CASEs with ctest under
# that label, so that `ctest -L alloc` runs one kind. One label per binary: doctest's
# discovery script cannot carry a list of labels.
function(monopod_test)
  cmake_parse_arguments(T "" "NAME;LABEL" "SOURCES;LIBS" ${ARGN})
  if(NOT T_LABEL MATCHES "^(unit|alloc|crosscheck|scenario|fault|soak)$")
    message(FATAL_ERROR "monopod_test(${T_NAME}): LABEL '${T_LABEL}' should be one of unit, alloc, crosscheck, scenario, fault, soak")
  endif()
  if(NOT T_LABEL IN_LIST MONOPOD_TEST_LABELS)
    return()  # this build runs other kinds (scripts/test.sh: the sanitizer build, unit and fault)
  endif()
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE monopod_test_main ${T_LIBS})
  set_target_properties(${T_NAME} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  if(T_LABEL STREQUAL "alloc")  # Eigen's malloc check armed (cmake/MonopodPch.cmake)
    set_target_properties(${T_NAME} PROPERTIES MONOPOD_PCH_OPTIONS "${MONOPOD_ALLOC_TEST_OPTIONS}")
  endif()
  doctest_discover_tests(${T_NAME} TEST_PREFIX "${T_NAME}:" PROPERTIES LABELS ${T_LABEL})
endfunction()

# Every test of the sanitizer build also carries the label sanitize (`ctest -L sanitize`).
if(MONOPOD_SANITIZE)
  set_property(DIRECTORY PROPERTY LABELS sanitize)
endif()
foreach(dir core params robots integrators laws sim cli scenario failtest fault browser python)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# The installed package as another project uses it (tests/consumer): install, find_package,
# build, run a balanced second; pkg-config flags compile.
find_program(MONOPOD_PKG_CONFIG pkg-config)
if(MONOPOD_PKG_CONFIG AND TARGET monopod_cli)
  add_test(NAME package:consumer
           COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR} -DSRC=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                   -DWORK=${CMAKE_BINARY_DIR}/consumer -DCXX=${CMAKE_CXX_COMPILER}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/consumer.cmake)
  set_tests_properties(package:consumer PROPERTIES LABELS unit)
endif()
