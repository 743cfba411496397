# Faults in the hot loop: bad sensor values, singular configurations, integrator
# divergence, with floating-point traps on (label fault).
monopod_test(NAME fault_sensor SOURCES test_sensor_faults.cpp LABEL fault)
