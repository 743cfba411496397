# Whole plants in the runner: energy, the contact plant, located robot events, spring
# failure (label unit); no allocation (label alloc).
monopod_test(NAME sim_unit
             SOURCES test_energy.cpp test_floating_plant.cpp test_robot_events.cpp test_passive_failure.cpp
             LABEL unit)
monopod_test(NAME sim_alloc SOURCES test_floating_plant_alloc.cpp LABEL alloc)
