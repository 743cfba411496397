monopod_test(NAME test_sim_energy SOURCES test_energy.cpp LABEL unit)
monopod_test(NAME test_sim_floating_plant SOURCES test_floating_plant.cpp LABEL unit)
monopod_test(NAME test_sim_alloc SOURCES test_floating_plant_alloc.cpp LABEL alloc)
monopod_test(NAME test_sim_events SOURCES test_robot_events.cpp LABEL unit)
