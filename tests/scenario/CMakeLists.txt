# Paper scenarios and whole closed loops of the balance controller on the floating robot.
foreach(t test_springy_leg_scenario test_balance_hold test_balance_loop_alloc)
  set(label scenario)
  if(t STREQUAL test_balance_loop_alloc)
    set(label alloc)
  elseif(t STREQUAL test_balance_hold)
    set(label unit)
  endif()
  monopod_test(NAME ${t} SOURCES ${t}.cpp LABEL ${label})
endforeach()

# FRANK hopping (shortened): HOPFL, hip PFL, Raibert, the constant-angle runaway.
monopod_test(NAME test_frank_hopping_scenario SOURCES test_frank_hopping_scenario.cpp LABEL scenario)
