find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)

# The monopod CLI over the scenarios library (scenarios/registry.hpp). Each subcommand is
# its own translation unit; each scenario's run() is one of the library's.
add_executable(monopod_cli
  main.cpp run.cpp run_folder.cpp sweep.cpp sweep_spec.cpp config_file.cpp assignments.cpp robot_options.cpp inspect.cpp balance_point.cpp blocks.cpp report.cpp)
set_target_properties(monopod_cli PROPERTIES OUTPUT_NAME monopod)
# toml11 (libtoml11-dev) is header-only, reached as <toml.hpp> from config_file.cpp only.
target_link_libraries(monopod_cli PRIVATE monopod::scenarios monopod::config monopod_warnings CLI11::CLI11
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
# `monopod run` makes the figures and report.html with the scripts the scenarios library
# gathers in share/monopod/plots: beside bin/ in the build tree and once installed, else
# the build tree the CLI was built in (apps/monopod/report.hpp).
set_property(SOURCE report.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             MONOPOD_SOURCE_PLOTS_DIR="${MONOPOD_PLOTS_DIR}")
install(TARGETS monopod_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
