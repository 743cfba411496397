find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)

# What the CLI shares with the Python module (python/): --set parsing, the sweep's job,
# specs and rows, the run folder's lock and manifest, the figure scripts' runner and the
# sweep's map. A static library of the same
# objects, position-independent when the module links it (MONOPOD_PYTHON).
add_library(monopod_cli_core STATIC EXCLUDE_FROM_ALL assignments.cpp sweep.cpp sweep_spec.cpp run_folder.cpp report.cpp
            sweep_report.cpp)
target_include_directories(monopod_cli_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(monopod_cli_core PUBLIC monopod::scenarios monopod::config CLI11::CLI11 Threads::Threads
                      PRIVATE monopod_warnings)
if(MONOPOD_PYTHON)
  set_target_properties(monopod_cli_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
endif()

# The monopod CLI over the scenarios library (scenarios/registry.hpp). Each subcommand is
# its own translation unit; each scenario's run() is one of the library's.
add_executable(monopod_cli
  main.cpp run.cpp config_file.cpp robot_options.cpp inspect.cpp balance_point.cpp blocks.cpp)
set_target_properties(monopod_cli PROPERTIES OUTPUT_NAME monopod)
# toml11 (libtoml11-dev) is header-only, reached as <toml.hpp> from config_file.cpp only.
target_link_libraries(monopod_cli PRIVATE monopod_cli_core monopod::scenarios monopod::config monopod_warnings
                      CLI11::CLI11 Threads::Threads)
# `monopod sweep --mpi`: compiled in with MONOPOD_MPI (sweep_mpi.cpp, linked to MPI); without
# it, sweep_mpi_off.cpp says how to get it. The rest of the CLI never calls MPI.
if(MONOPOD_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  target_sources(monopod_cli PRIVATE sweep_mpi.cpp)
  target_link_libraries(monopod_cli PRIVATE MPI::MPI_CXX)
else()
  target_sources(monopod_cli PRIVATE sweep_mpi_off.cpp)
endif()
set(MONOPOD_SWEEP_MPI_OFF ${CMAKE_CURRENT_SOURCE_DIR}/sweep_mpi_off.cpp PARENT_SCOPE)  # the Python module's
# `monopod run` makes the figures and report.html with the scripts the scenarios library
# gathers in share/monopod/plots: beside bin/ in the build tree and once installed, else
# the build tree the CLI was built in (apps/monopod/report.hpp).
set_property(SOURCE report.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             MONOPOD_SOURCE_PLOTS_DIR="${MONOPOD_PLOTS_DIR}")
# The CLI's own code (arguments, config files, JSON, run folders, the sweep's bookkeeping)
# runs outside every simulation loop: the simulations are the scenario libraries', compiled
# at the build type's level. In optimised builds it is compiled at -O1 (after the build
# type's -O3, so it wins): a third less compile time, no change a run can measure
# (bench/README.md, "Compile time per translation unit").
# The precompiled header of these two is built at -O1 too (cmake/MonopodPch.cmake).
foreach(t monopod_cli_core monopod_cli)
  target_compile_options(${t} PRIVATE $<$<CONFIG:Release,RelWithDebInfo>:-O1>)
  set_target_properties(${t} PROPERTIES MONOPOD_PCH_OPTIONS "$<$<CONFIG:Release,RelWithDebInfo>:-O1>")
endforeach()
install(TARGETS monopod_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
