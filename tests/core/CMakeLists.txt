# The core: composition, the closed-loop runner, hybrid events, renaming, the Controller,
# signal parts, whole-file writes (label unit), and the allocation checks (label alloc).
monopod_test(NAME core_unit
             SOURCES test_compose.cpp test_closed_loop.cpp test_hybrid.cpp test_rename_controller.cpp
                     test_write_whole_file.cpp test_signal_parts.cpp
             LABEL unit)
monopod_test(NAME core_alloc SOURCES test_closed_loop_alloc.cpp test_alloc_guard.cpp LABEL alloc)
foreach(t core_unit core_alloc)
  if(TARGET ${t})
    target_include_directories(${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/..)
  endif()
endforeach()
if(NOT "alloc" IN_LIST MONOPOD_TEST_LABELS)
  return()
endif()
# Eigen's own heap check must abort a Release build that allocates (WILL_FAIL).
add_executable(eigen_malloc_denied eigen_malloc_denied.cpp)
target_link_libraries(eigen_malloc_denied PRIVATE monopod::monopod)
target_include_directories(eigen_malloc_denied PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
set_target_properties(eigen_malloc_denied PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests
                      MONOPOD_PCH_OPTIONS "${MONOPOD_ALLOC_TEST_OPTIONS}")
add_test(NAME alloc:eigen_malloc_denied_aborts COMMAND eigen_malloc_denied)
set_tests_properties(alloc:eigen_malloc_denied_aborts PROPERTIES WILL_FAIL TRUE LABELS alloc)
