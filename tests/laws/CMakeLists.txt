# Laws family: pole placement, preview filter, zero insertion, balance law, torque map, command.
monopod_test(NAME laws_pole_placement SOURCES test_pole_placement.cpp LABEL unit)
monopod_test(NAME laws_preview_filter SOURCES test_preview_filter.cpp LABEL unit)
monopod_test(NAME laws_preview_window SOURCES test_preview_window.cpp LABEL unit)
monopod_test(NAME laws_sampled_torque SOURCES test_sampled_torque.cpp LABEL unit)
monopod_test(NAME laws_linear_closed_loop SOURCES test_linear_closed_loop.cpp LABEL unit)
monopod_test(NAME laws_balance_torque SOURCES test_balance_torque.cpp LABEL unit)
monopod_test(NAME laws_alloc SOURCES test_laws_alloc.cpp LABEL alloc)
monopod_test(NAME laws_shared_model SOURCES test_shared_model.cpp LABEL unit)
foreach(t laws_pole_placement laws_preview_filter laws_preview_window laws_sampled_torque laws_linear_closed_loop laws_balance_torque laws_alloc)
  target_include_directories(${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()
monopod_test(NAME laws_dual SOURCES test_dual.cpp LABEL unit)
monopod_test(NAME laws_hosm_observer SOURCES test_hosm_observer.cpp LABEL unit)
target_include_directories(laws_hosm_observer PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
monopod_test(NAME laws_hosm_alloc SOURCES test_hosm_alloc.cpp LABEL alloc)
target_include_directories(laws_hosm_alloc PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

# FRANK's stance laws: HOPFL (eqs. 5-11) and the hip PFL (eq. 19), their jets, closed loop.
monopod_test(NAME laws_hopfl SOURCES test_hopfl.cpp LABEL unit)
target_include_directories(laws_hopfl PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
monopod_test(NAME laws_frank_alloc SOURCES test_frank_alloc.cpp LABEL alloc)
target_include_directories(laws_frank_alloc PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

# FRANK's step-length control: the SLIP perturbation series (eq. 12), the body
# approximations (eqs. 16-21) and the planner (Section V).
monopod_test(NAME laws_slip_series SOURCES test_slip_series.cpp LABEL unit)
monopod_test(NAME laws_frank_step_planner SOURCES test_frank_step_planner.cpp LABEL unit)
monopod_test(NAME laws_frank_step_planner_alloc SOURCES test_frank_step_planner_alloc.cpp LABEL alloc)
target_include_directories(laws_frank_step_planner_alloc PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# The flight foot-placement landing law (laws/balance/flight_foot_placement.hpp).
monopod_test(NAME laws_landing_flight SOURCES test_landing_flight.cpp LABEL unit)
# The take-off law of the HOSM landing (laws/balance/takeoff_spin_null.hpp).
monopod_test(NAME laws_landing_takeoff SOURCES test_landing_takeoff.cpp LABEL unit)
