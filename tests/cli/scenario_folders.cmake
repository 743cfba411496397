# A scenario is one folder: scenarios/<name>/ (the name with '_' for '-') for every scenario
# `monopod list` shows, with its run.cpp and its config.toml, and no folder with a run.cpp
# that the registry does not list. config.toml is the scenario's paper run as
# `monopod run NAME --print-config` writes it: byte-identical to what the CLI prints now (so
# it cannot go stale), and it reads back as itself through --config.
# Regenerate with: for s in $(monopod list | grep -o '^[a-z0-9-]*'); do
#   monopod run $s --print-config > scenarios/$(echo $s | tr - _)/config.toml; done
# -DCLI=<monopod> -DDIR=<scenarios>
cmake_minimum_required(VERSION 3.20)  # IN_LIST
execute_process(COMMAND ${CLI} list OUTPUT_VARIABLE listing)
string(REPLACE "\n" ";" lines "${listing}")
set(listed "")
foreach(line IN LISTS lines)
  if(NOT line MATCHES "^([a-z0-9-]+) ")
    continue()
  endif()
  set(s ${CMAKE_MATCH_1})
  string(REPLACE "-" "_" folder ${s})
  list(APPEND listed ${folder})
  set(toml ${DIR}/${folder}/config.toml)
  if(NOT EXISTS ${DIR}/${folder}/run.cpp)
    message(FATAL_ERROR "scenario ${s}: scenarios/${folder}/run.cpp is missing")
  endif()
  if(NOT EXISTS ${toml})
    message(FATAL_ERROR "scenarios/${folder}/config.toml is missing (write it with monopod run ${s} --print-config)")
  endif()
  execute_process(COMMAND ${CLI} run ${s} --print-config OUTPUT_VARIABLE now RESULT_VARIABLE rc)
  file(READ ${toml} kept)
  if(NOT rc EQUAL 0 OR NOT now STREQUAL kept)
    message(FATAL_ERROR "scenarios/${folder}/config.toml differs from monopod run ${s} --print-config: regenerate it")
  endif()
  execute_process(COMMAND ${CLI} run ${s} --config ${toml} --print-config OUTPUT_VARIABLE back RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0 OR NOT back STREQUAL kept)
    message(FATAL_ERROR "scenarios/${folder}/config.toml does not read back as itself")
  endif()
  message(STATUS "${s}: scenarios/${folder}/ has its run.cpp and a current config.toml")
endforeach()
file(GLOB runs RELATIVE ${DIR} ${DIR}/*/run.cpp)
foreach(r IN LISTS runs)
  get_filename_component(folder ${r} DIRECTORY)
  if(NOT folder IN_LIST listed)
    message(FATAL_ERROR "scenarios/${folder}/ has a run.cpp but `monopod list` does not show it: add it to scenarios/registry.hpp")
  endif()
endforeach()
