# examples/configs/NAME.toml is each scenario's paper run as `monopod run NAME
# --print-config` writes it: one file per scenario `monopod list` shows, byte-identical to
# what the CLI prints now (so an example cannot go stale), and it runs as a --config.
# Regenerate with: for s in $(monopod list | grep -o '^[a-z0-9-]*'); do
#   monopod run $s --print-config > examples/configs/$s.toml; done
# -DCLI=<monopod> -DDIR=<examples/configs>
execute_process(COMMAND ${CLI} list OUTPUT_VARIABLE listing)
string(REPLACE "\n" ";" lines "${listing}")
foreach(line IN LISTS lines)
  if(NOT line MATCHES "^([a-z0-9-]+) ")
    continue()
  endif()
  set(s ${CMAKE_MATCH_1})
  if(NOT EXISTS ${DIR}/${s}.toml)
    message(FATAL_ERROR "examples/configs/${s}.toml is missing (write it with monopod run ${s} --print-config)")
  endif()
  execute_process(COMMAND ${CLI} run ${s} --print-config OUTPUT_VARIABLE now RESULT_VARIABLE rc)
  file(READ ${DIR}/${s}.toml kept)
  if(NOT rc EQUAL 0 OR NOT now STREQUAL kept)
    message(FATAL_ERROR "examples/configs/${s}.toml differs from monopod run ${s} --print-config: regenerate it")
  endif()
  execute_process(COMMAND ${CLI} run ${s} --config ${DIR}/${s}.toml --print-config OUTPUT_VARIABLE back RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0 OR NOT back STREQUAL kept)
    message(FATAL_ERROR "examples/configs/${s}.toml does not read back as itself")
  endif()
  message(STATUS "${s}: examples/configs/${s}.toml is current")
endforeach()
