# Laws, one binary per family and label.
# Balance (ICRA 2021): pole placement, preview filter and window, zero insertion, balance
# law, torque map, command, sampled torque, the shared model evaluation, dual numbers
# through the chain, the landing laws (flight foot placement, take-off spin null).
monopod_test(NAME laws_balance
             SOURCES test_pole_placement.cpp test_preview_filter.cpp test_preview_window.cpp
                     test_sampled_torque.cpp test_linear_closed_loop.cpp test_balance_torque.cpp
                     test_shared_model.cpp test_dual.cpp test_landing_flight.cpp test_landing_takeoff.cpp
             LABEL unit)
# HOSM: the observer on a recorded robot trajectory.
monopod_test(NAME laws_hosm SOURCES test_hosm_observer.cpp LABEL unit)
# FRANK: HOPFL (eqs. 5-11) and the hip PFL (eq. 19), their jets, the closed loop; the SLIP
# perturbation series (eq. 12), the body approximations (eqs. 16-21), the step planner
# (Section V).
monopod_test(NAME laws_frank SOURCES test_hopfl.cpp test_slip_series.cpp test_frank_step_planner.cpp LABEL unit)
# No allocation in any family's blocks.
monopod_test(NAME laws_alloc
             SOURCES test_laws_alloc.cpp test_hosm_alloc.cpp test_frank_alloc.cpp test_frank_step_planner_alloc.cpp
             LABEL alloc)
foreach(t laws_balance laws_hosm laws_frank laws_alloc)
  if(TARGET ${t})
    target_include_directories(${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  endif()
endforeach()
