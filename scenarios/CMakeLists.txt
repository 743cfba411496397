# The scenarios library: one folder per scenario (scenarios/<name>/: params.hpp,
# simulation.hpp, run.cpp, plot.py, config.toml, test*.cpp), the list of them in
# registry.hpp. Each run.cpp is its own translation unit, so a change to one scenario
# recompiles one file. Folders are picked up as they are added; tests/cli checks that every
# folder is registered (monopod list) and the registry names no folder that is missing.
file(GLOB scenario_runs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/run.cpp)
# Built when a target links it (the CLI), not by the test-only builds.
add_library(monopod_scenarios STATIC EXCLUDE_FROM_ALL ${scenario_runs})
add_library(monopod::scenarios ALIAS monopod_scenarios)
# Reached as <scenarios/registry.hpp>, <scenarios/NAME/params.hpp>: private to this tree.
target_include_directories(monopod_scenarios PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(monopod_scenarios PUBLIC monopod::monopod PRIVATE monopod_warnings)

# The figure scripts, as `monopod run` finds them (apps/monopod/report.hpp): NAME.py (from
# scenarios/<name>/plot.py), report.py, report.js and sweep_report.py (`monopod sweep`'s
# map) in share/monopod/plots, in the build tree (beside bin/) and installed.
set(plots_dir ${CMAKE_BINARY_DIR}/share/monopod/plots)
set(MONOPOD_PLOTS_DIR ${plots_dir} PARENT_SCOPE)
file(GLOB scenario_dirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
set(scenario_folders "")
foreach(dir IN LISTS scenario_dirs)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/run.cpp)
    list(APPEND scenario_folders ${dir})
    string(REPLACE "_" "-" name ${dir})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/plot.py)
      configure_file(${dir}/plot.py ${plots_dir}/${name}.py COPYONLY)
    endif()
  endif()
endforeach()
set(MONOPOD_SCENARIO_FOLDERS ${scenario_folders} PARENT_SCOPE)
configure_file(report/report.py ${plots_dir}/report.py COPYONLY)
configure_file(report/report.js ${plots_dir}/report.js COPYONLY)
configure_file(report/sweep_report.py ${plots_dir}/sweep_report.py COPYONLY)
if(MONOPOD_BUILD_APPS)
  install(DIRECTORY ${plots_dir}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/monopod/plots
          FILES_MATCHING PATTERN "*.py" PATTERN "*.js")
endif()
