# Faults in the hot loop: bad sensor values, singular configurations, integrator
# divergence, observer and FRANK faults, with floating-point traps on (label fault).
monopod_test(NAME fault_hot_loop
             SOURCES test_sensor_faults.cpp test_integrator_divergence.cpp test_observer_faults.cpp test_frank_faults.cpp
             LABEL fault)
if(TARGET fault_hot_loop)
  target_include_directories(fault_hot_loop PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
endif()
monopod_test(NAME fault_soak SOURCES test_soak.cpp LABEL soak)
if(NOT TARGET fault_soak)
  return()  # soak tests not built here (MONOPOD_TEST_LABELS)
endif()
target_compile_definitions(fault_soak PRIVATE MONOPOD_SOAK_TICKS=100000 "MONOPOD_SOAK_LABEL=\"1e5\"")
target_include_directories(fault_soak PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
add_executable(fault_soak_long test_soak.cpp)
target_link_libraries(fault_soak_long PRIVATE monopod_test_main)
target_compile_definitions(fault_soak_long PRIVATE MONOPOD_SOAK_TICKS=10000000 "MONOPOD_SOAK_LABEL=\"1e7\"")
target_include_directories(fault_soak_long PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
set_target_properties(fault_soak_long PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
add_test(NAME soak:1e7_ticks COMMAND fault_soak_long CONFIGURATIONS soak)
set_tests_properties(soak:1e7_ticks PROPERTIES LABELS soak TIMEOUT 3600)
