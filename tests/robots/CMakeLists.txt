# Robots family: SpringyDip / RigidDip dynamics, presets, static balance.
monopod_test(NAME robots_dynamics
             SOURCES test_springy_dip.cpp test_rigid_and_params.cpp
             LABEL unit)
monopod_test(NAME robots_static_balance SOURCES test_static_balance.cpp LABEL unit)
monopod_test(NAME robots_alloc SOURCES test_alloc.cpp LABEL alloc)

# H and C against MuJoCo 2.2.2 (random states and random parameter sets).
monopod_test(NAME robots_mujoco_crosscheck SOURCES test_mujoco_crosscheck.cpp
             LABEL crosscheck LIBS mujoco::mujoco monopod_support)

# The closed loop with contact and controller against MuJoCo's RK4 (shares the MuJoCo loop
# of the benchmarks, support/monopod_support/mujoco_loop.hpp).
monopod_test(NAME robots_mujoco_closed_loop SOURCES test_mujoco_closed_loop.cpp
             LABEL crosscheck LIBS mujoco::mujoco monopod_support)

# The model concept and the generic contact plant; dual numbers through the models.
monopod_test(NAME robots_model SOURCES test_model.cpp LABEL unit)
monopod_test(NAME robots_dual SOURCES test_dual.cpp LABEL unit)

# FRANK (series-elastic hopper): model, energies, impact maps; H and C against MuJoCo.
monopod_test(NAME robots_frank SOURCES test_frank.cpp LABEL unit)
monopod_test(NAME robots_frank_mujoco SOURCES test_frank_mujoco.cpp
             LABEL crosscheck LIBS mujoco::mujoco monopod_support)
monopod_test(NAME robots_frank_plant SOURCES test_frank_plant.cpp LABEL unit)
monopod_test(NAME robots_state_columns SOURCES test_state_columns.cpp LABEL unit)

# The active SLIP (eqs. 1-2): H and C against the Lagrangian, energy, eq. (13), flight.
monopod_test(NAME robots_active_slip SOURCES test_active_slip.cpp LABEL unit)
