# monopod_bench: Google Benchmark programs comparing monopod with MuJoCo 2.2.2 and with a
# dynamic-size baseline (see bench/README.md). Release only: main() refuses to run without
# NDEBUG. The MJCF writer is shared with the tests (tests/support/springy_dip_mjcf.hpp).
find_package(benchmark REQUIRED)
include(MonopodMujoco)

add_executable(monopod_bench
  bench_main.cpp bench_dynamics.cpp bench_closed_loop.cpp bench_balance_tick.cpp bench_preview.cpp bench_scenario.cpp
  bench_hosm_scenario.cpp bench_frank_planner.cpp bench_frank_hop.cpp)
target_link_libraries(monopod_bench PRIVATE monopod::monopod monopod_support monopod_warnings benchmark::benchmark
                      mujoco::mujoco)
target_include_directories(monopod_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})
# The scenarios' simulation entry points it times (scenarios/CMakeLists.txt).
foreach(dir springy_leg hosm_spring_failure frank_step_length)
  if(TARGET monopod_scenario_${dir})
    target_link_libraries(monopod_bench PRIVATE monopod_scenario_${dir})
  endif()
endforeach()

# Instruction-count driver for bench/callgrind.sh: K ticks of one path, no timing code.
add_executable(monopod_tick_driver tick_driver.cpp)
target_link_libraries(monopod_tick_driver PRIVATE monopod::monopod monopod_support monopod_warnings)
target_include_directories(monopod_tick_driver PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
