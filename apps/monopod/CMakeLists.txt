find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)

# The monopod CLI. Each subcommand and each scenario's run() is its own translation unit,
# so a change to one scenario recompiles one file; scenarios/*.cpp are picked up as they
# are added (the list itself is scenarios/registry.hpp).
file(GLOB scenario_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/*.cpp)
add_executable(monopod_cli
  main.cpp run.cpp sweep.cpp config_file.cpp assignments.cpp robot_options.cpp inspect.cpp balance_point.cpp blocks.cpp report.cpp
  ${scenario_sources})
set_target_properties(monopod_cli PROPERTIES OUTPUT_NAME monopod)
# toml11 (libtoml11-dev) is header-only, reached as <toml.hpp> from config_file.cpp only.
target_link_libraries(monopod_cli PRIVATE monopod::monopod monopod_warnings CLI11::CLI11 nlohmann_json::nlohmann_json
                      Threads::Threads)
# `monopod sweep --mpi`: compiled in with MONOPOD_MPI (sweep_mpi.cpp, linked to MPI); without
# it, sweep_mpi_off.cpp says how to get it. The rest of the CLI never calls MPI.
if(MONOPOD_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  target_sources(monopod_cli PRIVATE sweep_mpi.cpp)
  target_link_libraries(monopod_cli PRIVATE MPI::MPI_CXX)
else()
  target_sources(monopod_cli PRIVATE sweep_mpi_off.cpp)
endif()
# `monopod run` makes the figures and report.html with the scripts of scenarios/plots: from the
# source tree in a build, from share/monopod/plots once installed (apps/monopod/report.hpp).
set_property(SOURCE report.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             MONOPOD_SOURCE_PLOTS_DIR="${PROJECT_SOURCE_DIR}/scenarios/plots")
install(TARGETS monopod_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios/plots/ DESTINATION ${CMAKE_INSTALL_DATADIR}/monopod/plots
        FILES_MATCHING PATTERN "*.py" PATTERN "*.js")
