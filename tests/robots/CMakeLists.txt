# Robots: the DIP family (SpringyDip / RigidDip dynamics, presets, static balance), the
# model concept and the generic contact plant, dual numbers through the models, state
# column names, FRANK (model, energies, impact maps, the hybrid plant) and the active SLIP
# (eqs. 1-2: H and C against the Lagrangian, energy, eq. 13, flight) (label unit).
monopod_test(NAME robots_unit
             SOURCES test_springy_dip.cpp test_rigid_and_params.cpp test_static_balance.cpp test_model.cpp
                     test_dual.cpp test_state_columns.cpp test_frank.cpp test_frank_plant.cpp test_active_slip.cpp
             LABEL unit)
monopod_test(NAME robots_alloc SOURCES test_alloc.cpp LABEL alloc)
# Against MuJoCo 2.2.2: H and C of the DIPs and FRANK (random states and parameter sets),
# and the closed loop with contact and controller against MuJoCo's RK4 (the MuJoCo loop of
# the benchmarks, support/monopod_support/mujoco_loop.hpp) (label crosscheck).
monopod_test(NAME robots_mujoco
             SOURCES test_mujoco_crosscheck.cpp test_mujoco_closed_loop.cpp test_frank_mujoco.cpp
             LABEL crosscheck LIBS mujoco::mujoco monopod_support)
