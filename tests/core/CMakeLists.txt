monopod_test(NAME test_core_compose SOURCES test_compose.cpp LABELS unit)
monopod_test(NAME test_core_closed_loop SOURCES test_closed_loop.cpp LABELS unit alloc)
target_include_directories(test_core_compose PRIVATE ${PROJECT_SOURCE_DIR}/examples ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(test_core_closed_loop PRIVATE ${PROJECT_SOURCE_DIR}/examples ${CMAKE_CURRENT_SOURCE_DIR})
