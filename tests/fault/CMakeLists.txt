# Faults in the hot loop: bad sensor values, singular configurations, integrator
# divergence, with floating-point traps on (label fault).
monopod_test(NAME fault_sensor SOURCES test_sensor_faults.cpp LABEL fault)
monopod_test(NAME fault_integrator SOURCES test_integrator_divergence.cpp LABEL fault)
target_include_directories(fault_integrator PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
monopod_test(NAME fault_observer SOURCES test_observer_faults.cpp LABEL fault)
target_include_directories(fault_observer PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
monopod_test(NAME fault_frank SOURCES test_frank_faults.cpp LABEL fault)
# Soak: 1e5 ticks (100 s simulated) in every run; 1e7 ticks (2.8 h simulated) only with
# `ctest -C soak -L soak` (minutes of wall time: not in the default run).
monopod_test(NAME fault_soak SOURCES test_soak.cpp LABEL soak)
if(NOT TARGET fault_soak)
  return()  # not in the sanitizer build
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
