# The CLI's contract with its users: bad words give one line naming the word and what is
# accepted, and a non-zero exit; good calls print what they promise.
if(NOT TARGET monopod_cli)
  return()
endif()
function(monopod_cli_test name exit expect)
  add_test(NAME cli:${name}
           COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:monopod_cli> "-DARGS=${ARGN}" -DEXIT=${exit}
                   "-DEXPECT=${expect}" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_cli.cmake)
  set_tests_properties(cli:${name} PROPERTIES LABELS unit)
endfunction()
set(out ${CMAKE_CURRENT_BINARY_DIR}/out)
monopod_cli_test(unknown_command nonzero "unknown command 'frob', accepted: list, run" frob)
monopod_cli_test(unknown_scenario nonzero "unknown scenario 'nope', accepted: springy-leg, damped-oscillator" run nope --out ${out})
monopod_cli_test(unknown_option nonzero "--bogus.*run accepts: .*--out, --config, --set" run damped-oscillator --out ${out} --bogus 1)
monopod_cli_test(unknown_parameter nonzero "unknown parameter 'kq', accepted: kp, kd" run damped-oscillator --out ${out} --set kq=1)
monopod_cli_test(malformed_value nonzero "malformed value 'abc' for kp" run damped-oscillator --out ${out} --set kp=abc)
monopod_cli_test(malformed_set nonzero "malformed --set 'kp', should be NAME=VALUE" run damped-oscillator --out ${out} --set kp)
monopod_cli_test(unknown_preset nonzero "unknown preset 'nope', accepted: icra2021" inspect springy-dip --preset nope --base fixed --q 0,0,0 --dq 0,0,0)
monopod_cli_test(wrong_size nonzero "expected 3 comma-separated values" inspect springy-dip --preset icra2021 --base fixed --q 0,0 --dq 0,0,0)
monopod_cli_test(list 0 "springy-leg .*damped-oscillator" list)
monopod_cli_test(run_toy 0 "max error" run damped-oscillator --out ${out} --set duration=1)
monopod_cli_test(inspect_json 0 "\"H\": \\[" inspect springy-dip --preset icra2021 --base floating --q 0,0,0.5,-0.01,0 --dq 0,0,0,0,0)
monopod_cli_test(balance_point_json 0 "\"Tc\": 0.257" balance-point springy-dip --preset icra2021 --qa 0)
# The paper scenario through the CLI, as a user runs it (label scenario).
monopod_cli_test(run_springy_leg 0 "Tc min during tracking +0.2112 s +0.21" run springy-leg --out ${out}/springy-leg)
set_tests_properties(cli:run_springy_leg PROPERTIES LABELS scenario)

# The README's example is the compiled one, and it runs.
add_test(NAME readme:compose_block_is_the_example
         COMMAND ${CMAKE_COMMAND} -DREADME=${PROJECT_SOURCE_DIR}/README.md
                 -DEXAMPLE=${PROJECT_SOURCE_DIR}/examples/compose/compose_pipeline.cpp
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/readme_example.cmake)
set_tests_properties(readme:compose_block_is_the_example PROPERTIES LABELS unit)
if(TARGET compose_pipeline)
  add_test(NAME example:compose_pipeline COMMAND compose_pipeline WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(example:compose_pipeline PROPERTIES LABELS scenario PASS_REGULAR_EXPRESSION "qa = 0.3000 rad after the ramp to 0.3 rad; faults: 0;")
endif()
