# Paper scenarios and whole closed loops of the balance controller on the floating robot.
foreach(t test_springy_leg_scenario test_springy_leg_sampled test_balance_hold test_balance_loop_alloc test_failed_run)
  set(label scenario)
  if(t STREQUAL test_balance_loop_alloc)
    set(label alloc)
  elseif(t STREQUAL test_balance_hold OR t STREQUAL test_failed_run)
    set(label unit)
  endif()
  monopod_test(NAME ${t} SOURCES ${t}.cpp LABEL ${label})
endforeach()
# The HOSM paper's scenario and its allocation check.
monopod_test(NAME test_hosm_spring_failure_scenario SOURCES test_hosm_spring_failure_scenario.cpp LABEL scenario)
monopod_test(NAME test_hosm_loop_alloc SOURCES test_hosm_loop_alloc.cpp LABEL alloc)

# FRANK hopping (shortened): HOPFL, hip PFL, Raibert, the constant-angle runaway.
monopod_test(NAME test_frank_hopping_scenario SOURCES test_frank_hopping_scenario.cpp LABEL scenario)

# FRANK step-length control (shortened): the planner in the loop, beside Raibert's law alone.
monopod_test(NAME test_frank_step_length_scenario SOURCES test_frank_step_length_scenario.cpp LABEL scenario)
# The flight landing law of hosm-spring-failure against the paper's.
monopod_test(NAME test_hosm_landing_law SOURCES test_hosm_landing_law.cpp LABEL scenario)
# The take-off law (no spin at lift-off) with the flight law, against the paper's landing.
monopod_test(NAME test_hosm_takeoff_law SOURCES test_hosm_takeoff_law.cpp LABEL scenario)
