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
monopod_cli_test(unknown_command 2 "unknown command 'frob', accepted: list, run" frob)
monopod_cli_test(unknown_option 2 "--bogus.*run accepts: .*--out, --config, --set" run damped-oscillator --out ${out} --bogus 1)
monopod_cli_test(unknown_parameter 2 "unknown parameter 'kq', accepted: kp, kd" run damped-oscillator --out ${out} --set kq=1)
monopod_cli_test(malformed_value 2 "malformed value 'abc' for kp" run damped-oscillator --out ${out} --set kp=abc)
monopod_cli_test(malformed_set 2 "malformed --set 'kp', should be NAME=VALUE" run damped-oscillator --out ${out} --set kp)
monopod_cli_test(unknown_preset 2 "unknown preset 'nope', accepted: icra2021" inspect springy-dip --preset nope --base fixed --q 0,0,0 --dq 0,0,0)
monopod_cli_test(wrong_size 2 "expected 3 comma-separated values" inspect springy-dip --preset icra2021 --base fixed --q 0,0 --dq 0,0,0)
monopod_cli_test(no_out 2 "run damped-oscillator: --out DIR is required" run damped-oscillator)
monopod_cli_test(set_leaf 0 "\n\\[robot\\][^[]*\nK = 2500.0  # N/m: leg spring stiffness" run springy-leg --set K=2500 --print-config)
monopod_cli_test(set_path 0 "\nmu = 0.6  #" run springy-leg --set ground.mu=0.6 --print-config)
monopod_cli_test(set_choice 0 "\nintegrator = \"dormand_prince54\"" run springy-leg --set integrator=dormand_prince54 --print-config)
monopod_cli_test(set_controller 0 "\ncontroller = \"sampled\"" run springy-leg --set controller=sampled --print-config)
monopod_cli_test(bad_controller 2 "malformed value 'zoh' for controller, should be one of continuous, zero_order_hold, sampled" run springy-leg --set controller=zoh --print-config)
monopod_cli_test(set_bool 0 "\nlanding_zeros_track = true" run springy-leg --set landing_zeros_track=true --print-config)
monopod_cli_test(bad_choice 2 "malformed value 'rk4' for integrator, should be one of dormand_prince54, trapezoidal" run springy-leg --set integrator=rk4 --print-config)
monopod_cli_test(bad_bool 2 "malformed value '1' for landing_zeros_track, should be true or false" run springy-leg --set landing_zeros_track=1 --print-config)
monopod_cli_test(bad_value_as_written 2 "monopod: K = -1 \\(N/m\\), should be > 0" run springy-leg --set K=-1 --print-config)
monopod_cli_test(bad_relation 2 "robot.c2 = 0.4 \\(m\\), should be in \\[0, robot.l2 = 0.3\\]" run springy-leg --set robot.c2=0.4 --print-config)
monopod_cli_test(step_length_bad_value 2 "planner.phi_thresh = -1 \\(rad\\), should be in \\[0.001, 0.5\\]" run frank-step-length --set planner.phi_thresh=-1 --print-config)
monopod_cli_test(step_length_bad_relation 2 "planner.ts_max = 0.01 \\(s\\), should be > planner.ts_min = 0.03" run frank-step-length --set planner.ts_max=0.01 --print-config)
monopod_cli_test(config_extension 2 "config file 'a.yaml' should end in .toml or .json" run springy-leg --config a.yaml --print-config)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/bad_line.toml "tick = 0.001\n[robot]\nK = 2x00\n")
monopod_cli_test(config_bad_toml_line 2 "bad_line.toml:3: " run springy-leg --config ${CMAKE_CURRENT_BINARY_DIR}/bad_line.toml --print-config)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/unknown.toml "tick = 0.001\n[robot]\nKK = 1.0\n")
monopod_cli_test(config_unknown_name 2 "unknown.toml:3: unknown parameter 'robot.KK', accepted: integrator, " run springy-leg --config ${CMAKE_CURRENT_BINARY_DIR}/unknown.toml --print-config)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/flat.json "{\"K\": 2500, \"integrator\": \"dormand_prince54\"}")
monopod_cli_test(config_json 0 "integrator = \"dormand_prince54\".*\nK = 2500.0" run springy-leg --config ${CMAKE_CURRENT_BINARY_DIR}/flat.json --print-config)
monopod_cli_test(run_too_long 2 "the run would be 7000000006.25[0-9]* s long \\(gap = 1e\\+09 s, .*: its logs would need .* rows, should be at most 1e\\+07" run springy-leg --out ${out} --set gap=1e9)
monopod_cli_test(inspect_rigid 0 "\"contacts\"" inspect rigid-dip --q 0,0,0.54,0)
monopod_cli_test(inspect_wrong_size_from_model 2 "--q: expected 4 comma-separated values \\(nq values for --base floating\\)" inspect rigid-dip --q 0,0,0.54,0,0)
monopod_cli_test(inspect_active_slip 0 "\"kinetic_energy\": 4\\.8402" inspect active-slip --q 0.1,0.5248 --dq 1,-1)
monopod_cli_test(inspect_set 2 "monopod: K = -1 \\(N/m\\), should be > 0" inspect springy-dip --preset icra2021 --set K=-1 --base fixed --q 0,0,0)
add_test(NAME cli:registry_list_and_set
         COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:monopod_cli> -DOUT=${out} -P ${CMAKE_CURRENT_SOURCE_DIR}/registry_cli.cmake)
set_tests_properties(cli:registry_list_and_set PROPERTIES LABELS unit)
# A valid run that fails (RK4 unstable at this tick: the state overflows): exit 1, status failed.
monopod_cli_test(run_failed 1 "monopod: damped-oscillator failed: .*the integrator refused the step \\(nonfinite_state\\), at t = [0-9.e+]+ s in the run phase" run damped-oscillator --out ${out}/failed --set tick=1 --set duration=1000)
# A landing far too hard for the contact: the run fails, and says what, when and in which
# phase in one line; summary.json says "failed" with the same reason (tests/scenario).
monopod_cli_test(run_failed_landing 1 "monopod: springy-leg failed: the integrator refused the step \\(step_size_underflow\\), at t = 2.38[0-9]* s in the landing phase" run springy-leg --out ${out}/failed-landing --set touchdown_speed=50)
monopod_cli_test(out_not_writable 2 "--out /proc/monopod-out: the output folder cannot be written" run damped-oscillator --out /proc/monopod-out)
monopod_cli_test(run_toy 0 "max error" run damped-oscillator --out ${out} --set duration=1)
monopod_cli_test(inspect_json 0 "\"H\": \\[" inspect springy-dip --preset icra2021 --base floating --q 0,0,0.5,-0.01,0 --dq 0,0,0,0,0)
monopod_cli_test(balance_point_json 0 "\"Tc\": 0.257" balance-point springy-dip --preset icra2021 --qa 0)
# The paper scenario through the CLI, as a user runs it (label scenario).
monopod_cli_test(run_springy_leg 0 "Tc min during tracking +0.2112 s +0.21" run springy-leg --out ${out}/springy-leg)
set_tests_properties(cli:run_springy_leg PROPERTIES LABELS scenario)
monopod_cli_test(run_hosm_spring_failure 0 "spring failure at 70 mm \\(fitted\\) +0.0114 s +0.0114.*survival fraction, hosm +stays up \\(one point\\) +0\\.[0-9]" run hosm-spring-failure --out ${out}/hosm-spring-failure)
set_tests_properties(cli:run_hosm_spring_failure PROPERTIES LABELS scenario)
monopod_cli_test(run_hosm_landing_map 0 "cells up at t = 2 s \\(of 3\\).*\n  hosm +1 +0 +1 +0\n.*kept by landing_law: all; best_law = paper" run hosm-landing-map --out ${out}/hosm-landing-map --set cx_steps=3 --set speed_steps=1 --set speed_min=5 --set speed_max=5)
set_tests_properties(cli:run_hosm_landing_map PROPERTIES LABELS scenario)
foreach(scenario damped-oscillator springy-leg hosm-spring-failure)
  file(MAKE_DIRECTORY ${out}/round-trip-${scenario})
  add_test(NAME cli:config_round_trip_${scenario}
           COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:monopod_cli> -DSCENARIO=${scenario}
                   -DOUT=${out}/round-trip-${scenario} -P ${CMAKE_CURRENT_SOURCE_DIR}/config_round_trip.cmake)
  set_tests_properties(cli:config_round_trip_${scenario} PROPERTIES LABELS scenario)
endforeach()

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
# Two runs of every scenario write byte-identical logs and summaries (label scenario).
add_test(NAME cli:determinism
         COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:monopod_cli> -DOUT=${out}/determinism
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/determinism.cmake)
set_tests_properties(cli:determinism PROPERTIES LABELS scenario)
# Every scenario into DIR/NAME/, then one table of the key figures (label scenario).
monopod_cli_test(run_all 0 "all scenarios: key figures.*springy-leg +bounce lift-off +2.5091 s +2.49[0-9]* s.*scenarios, 0 failed" run all --out ${out}/all --quiet)
set_tests_properties(cli:run_all PROPERTIES LABELS scenario)
monopod_cli_test(run_all_no_set 2 "run all: runs every scenario with its defaults" run all --out ${out}/all --set K=1)
add_test(NAME cli:scenario_folders
         COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:monopod_cli> -DDIR=${PROJECT_SOURCE_DIR}/scenarios
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/scenario_folders.cmake)
set_tests_properties(cli:scenario_folders PROPERTIES LABELS unit)
# Parameter sweeps: thread-count independence, resume, failed runs (sweep_cli.cmake).
add_test(NAME cli:sweep COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:monopod_cli> -DOUT=${out}/sweep
                                -P ${CMAKE_CURRENT_SOURCE_DIR}/sweep_cli.cmake)
set_tests_properties(cli:sweep PROPERTIES LABELS unit)
monopod_cli_test(sweep_malformed_grid 2 "malformed --grid 'kp=1:2', should be NAME=LO:HI:N" sweep damped-oscillator --out ${out}/sw --grid kp=1:2)
monopod_cli_test(sweep_unknown_parameter 2 "unknown parameter 'kq', accepted: kp, kd" sweep damped-oscillator --out ${out}/sw --grid kq=1:2:2)
monopod_cli_test(sweep_nothing 2 "give at least one --grid" sweep damped-oscillator --out ${out}/sw)
monopod_cli_test(sweep_mpi_threads 2 "--threads 2 with --mpi: an MPI sweep runs one run at a time per rank" sweep damped-oscillator --out ${out}/sw --grid kp=1:2:2 --mpi --threads 2)
# The same sweep under mpirun (MONOPOD_MPI): rows identical to the single-process sweep's.
if(MONOPOD_MPI)
  add_test(NAME cli:sweep_mpi COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:monopod_cli> -DMPIEXEC=${MPIEXEC_EXECUTABLE}
                                      -DOUT=${out}/sweep-mpi -P ${CMAKE_CURRENT_SOURCE_DIR}/sweep_mpi.cmake)
  # CI runs as root; OpenMPI refuses root unless both are set.
  set_tests_properties(cli:sweep_mpi PROPERTIES LABELS unit
                       ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
else()
  monopod_cli_test(sweep_mpi_off 2 "sweep --mpi: this monopod was built without MPI.*-DMONOPOD_MPI=ON" sweep damped-oscillator --out ${out}/sw --grid kp=1:2:2 --mpi)
endif()
# The HOSM landing map by `monopod sweep` gives the same classes as hosm-landing-map's loop.
add_test(NAME cli:sweep_hosm_landing_map
         COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:monopod_cli> -DPYTHON=/usr/bin/python3
                 -DCHECK=${PROJECT_SOURCE_DIR}/scripts/landing_map_check.py -DOUT=${out}/sweep-landing-map
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/sweep_landing_map.cmake)
set_tests_properties(cli:sweep_hosm_landing_map PROPERTIES LABELS scenario)

# FRANK in the robot catalog: inspect prints its H and bias; its own presets.
monopod_cli_test(inspect_frank 0 "\"H\": \\[" inspect frank --q 0,0,0.1,0.05,0.5,0.01 --dq 0,0,1,0.5,-0.3,0.2)
monopod_cli_test(inspect_frank_preset 2 "unknown preset 'nope' for frank, accepted: table1" inspect frank --preset nope --q 0,0,0,0,0.5,0)
monopod_cli_test(inspect_frank_set 2 "monopod: K = -3 \\(N/m\\), should be > 0" inspect frank --set K=-3 --q 0,0,0,0,0.5,0)
# A disk that fills during a run, on a real tmpfs of 16 kB (skipped where it cannot be
# mounted: not root).
add_test(NAME cli:disk_full COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/disk_full.sh $<TARGET_FILE:monopod_cli>
                                    ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(cli:disk_full PROPERTIES LABELS unit SKIP_RETURN_CODE 77 RUN_SERIAL ON)
# The README's list of blocks and ports is `monopod blocks --markdown` (readme_blocks.cmake).
add_test(NAME readme:block_list_is_generated
         COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:monopod_cli> -DREADME=${PROJECT_SOURCE_DIR}/README.md -DOUT=${out}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/readme_blocks.cmake)
set_tests_properties(readme:block_list_is_generated PROPERTIES LABELS unit)
# Every block, plant and robot model of laws/ and robots/ is in its family's type list, with
# the header that defines it (catalog_headers.cmake) ...
add_test(NAME cli:catalog_every_header_is_listed
         COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:monopod_cli> -DROOT=${PROJECT_SOURCE_DIR}
                 -DINCLUDE=${PROJECT_SOURCE_DIR}/include/monopod -P ${CMAKE_CURRENT_SOURCE_DIR}/catalog_headers.cmake)
set_tests_properties(cli:catalog_every_header_is_listed PROPERTIES LABELS unit)
# ... and a block header that no list names fails it, naming the header and the type.
set(unlisted ${CMAKE_CURRENT_BINARY_DIR}/catalog_unlisted)
file(WRITE ${unlisted}/laws/balance/unlisted_gain.hpp
     "#pragma once\nnamespace monopod::laws {\ntemplate <class S = double>\nstruct UnlistedGain {\n"
     "  using scalar = S;\n  using inputs = signals<sig::u>;\n  using outputs = signals<sig::qa>;\n};\n}\n")
add_test(NAME cli:catalog_unlisted_block_fails
         COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:monopod_cli> -DROOT=${unlisted}
                 -DINCLUDE=${PROJECT_SOURCE_DIR}/include/monopod -P ${CMAKE_CURRENT_SOURCE_DIR}/catalog_headers.cmake)
set_tests_properties(cli:catalog_unlisted_block_fails PROPERTIES LABELS unit
                     PASS_REGULAR_EXPRESSION "laws/balance/unlisted_gain.hpp defines UnlistedGain \\(a block or plant\\),[ \n]+which is in no family's list")
# ... and so does a row that names a header which does not define its type.
add_test(NAME cli:catalog_moved_header_fails
         COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:monopod_cli> -DROOT=${PROJECT_SOURCE_DIR}
                 -DINCLUDE=${PROJECT_SOURCE_DIR}/include/monopod -DOUT=${out}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/catalog_moved_header.cmake)
set_tests_properties(cli:catalog_moved_header_fails PROPERTIES LABELS unit)
# The README's layout tree is made from the catalogs and the scenario list, and every
# top-level folder is in its Layout section (readme_layout.cmake).
add_test(NAME readme:layout_is_generated
         COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:monopod_cli> -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${out}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/readme_layout.cmake)
set_tests_properties(readme:layout_is_generated PROPERTIES LABELS unit)

# The CLI tests check the runs, not the figures: no report.html (tests/browser checks it).
get_property(cli_tests DIRECTORY PROPERTY TESTS)
set_property(TEST ${cli_tests} APPEND PROPERTY ENVIRONMENT MONOPOD_REPORT=off)

# With the report on: a figure script that fails leaves the run's outputs, exit 0, and one
# line naming the script and its error (here a missing module, as without matplotlib).
monopod_cli_test(report_not_made 0
                 "figures and report.html not made: report.py exited 1: ModuleNotFoundError: No module named 'matplotlib_is_not_installed' \\(--no-report skips them\\)"
                 run damped-oscillator --out ${out}/report_not_made --quiet)
set_tests_properties(cli:report_not_made PROPERTIES ENVIRONMENT "MONOPOD_PLOTS_DIR=${CMAKE_CURRENT_SOURCE_DIR}/failing_plots")
monopod_cli_test(no_report 0 "^damped-oscillator: final x[^\n]*\n$" run damped-oscillator --out ${out}/no_report --quiet --no-report)
set_tests_properties(cli:no_report PROPERTIES ENVIRONMENT "MONOPOD_PLOTS_DIR=${CMAKE_CURRENT_SOURCE_DIR}/failing_plots")
