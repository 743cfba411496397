# Faults in the hot loop: bad sensor values, singular configurations, integrator
# divergence, with floating-point traps on (label fault).
monopod_test(NAME fault_sensor SOURCES test_sensor_faults.cpp LABEL fault)
monopod_test(NAME fault_integrator SOURCES test_integrator_divergence.cpp LABEL fault)
target_include_directories(fault_integrator PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
