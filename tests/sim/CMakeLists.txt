monopod_test(NAME test_sim_energy SOURCES test_energy.cpp LABELS unit)
monopod_test(NAME test_sim_floating_plant SOURCES test_floating_plant.cpp LABELS unit alloc)
