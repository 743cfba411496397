# The scenarios library: one folder per scenario (scenarios/<name>/: params.hpp,
# simulation.hpp, run.cpp, plot.py, config.toml, test*.cpp), the list of them in
# registry.hpp. Each run.cpp is its own translation unit, so a change to one scenario
# recompiles one file. Folders are picked up as they are added; tests/cli checks that every
# folder is registered (monopod list) and the registry names no folder that is missing.
#
# A folder's simulation.cpp (its simulation entry points: the heavy template instantiations
# of its closed loops) is compiled once, into monopod_scenario_<folder>, which the run and
# the folder's tests link; the tests include the folder's simulation.hpp for its types.
# Built when a target links them (the CLI, a test), not by builds that need neither.
file(GLOB scenario_runs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/run.cpp)
add_library(monopod_scenarios STATIC EXCLUDE_FROM_ALL ${scenario_runs})
add_library(monopod::scenarios ALIAS monopod_scenarios)
# Reached as <scenarios/registry.hpp>, <scenarios/NAME/params.hpp>: private to this tree.
target_include_directories(monopod_scenarios PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(monopod_scenarios PUBLIC monopod::monopod PRIVATE monopod_warnings)
file(GLOB scenario_simulations CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/simulation.cpp)
foreach(src IN LISTS scenario_simulations)
  get_filename_component(dir ${src} DIRECTORY)
  get_filename_component(dir ${dir} NAME)
  add_library(monopod_scenario_${dir} STATIC EXCLUDE_FROM_ALL ${src})
  target_include_directories(monopod_scenario_${dir} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(monopod_scenario_${dir} PUBLIC monopod::monopod PRIVATE monopod_warnings)
  target_link_libraries(monopod_scenarios PUBLIC monopod_scenario_${dir})
  if(MONOPOD_PYTHON)  # linked into the Python module, a shared object
    set_target_properties(monopod_scenario_${dir} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  endif()
endforeach()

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
