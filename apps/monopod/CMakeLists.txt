find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)

# The monopod CLI. Each subcommand and scenario is its own translation unit, so a change
# to one scenario recompiles one file.
add_executable(monopod_cli
  main.cpp run.cpp scenario.cpp robot_options.cpp inspect.cpp balance_point.cpp
  scenarios/registry.cpp scenarios/damped_oscillator.cpp scenarios/springy_leg.cpp)
set_target_properties(monopod_cli PROPERTIES OUTPUT_NAME monopod)
target_link_libraries(monopod_cli PRIVATE monopod::monopod monopod_warnings CLI11::CLI11 nlohmann_json::nlohmann_json)
install(TARGETS monopod_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
