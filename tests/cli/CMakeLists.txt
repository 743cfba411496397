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
monopod_cli_test(bad_choice 2 "malformed value 'rk4' for integrator, should be one of dormand_prince54, trapezoidal, esdirk32" run springy-leg --set integrator=rk4 --print-config)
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
monopod_cli_test(out_not_writable 2 "--out '/proc/monopod-out': the output folder cannot be written" run damped-oscillator --out /proc/monopod-out)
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
# Every scenario into DIR/NAME/, then one table of the key figures (label scenario).
monopod_cli_test(run_all 0 "all scenarios: key figures.*springy-leg +bounce lift-off +2.5091 s +2.49[0-9]* s.*scenarios, 0 failed" run all --out ${out}/all --quiet)
set_tests_properties(cli:run_all PROPERTIES LABELS scenario FIXTURES_SETUP run_all)
monopod_cli_test(run_all_no_set 2 "run all: runs every scenario with its defaults" run all --out ${out}/all-no-set --set K=1)
# A second run of every scenario writes the logs and summaries of cli:run_all's, byte for
# byte (label scenario).
add_test(NAME cli:determinism
         COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:monopod_cli> -DOUT=${out}/determinism -DFIRST=${out}/all
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/determinism.cmake)
set_tests_properties(cli:determinism PROPERTIES LABELS scenario FIXTURES_REQUIRED run_all)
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

# ---- Hostile and unusual input (docs/reliability.md, "At the CLI and in config files") ----
# Crashes and hangs become exit 2 and one line. The run-length check every scenario and
# sweep point goes through (scenarios::validate): counted in double, so nothing wraps.
monopod_cli_test(run_length_wraps 2 "the run would be 4611686018427387904 s long \\(duration = 4611686018427387904 s, tick = 1 s\\): its logs would need 4611686018427387904 rows, should be at most 1e\\+07" run damped-oscillator --out ${out} --set duration=4.611686018427388e18 --set tick=1)
monopod_cli_test(run_length_denormal_tick 2 "its logs would need inf rows, should be at most 1e\\+07" run damped-oscillator --out ${out} --set tick=4.9e-324)
monopod_cli_test(run_length_endless 2 "its logs would need 1e\\+24 rows" run damped-oscillator --out ${out} --set duration=1e22 --set tick=0.01)
monopod_cli_test(run_length_tiny_tick 2 "its logs would need 5e\\+09 rows" run damped-oscillator --out ${out} --set tick=1e-9)
monopod_cli_test(run_length_under_a_tick 2 "the run would be 1 s long \\(duration = 1 s, tick = 2 s\\): shorter than one tick" run damped-oscillator --out ${out} --set duration=1 --set tick=2)
monopod_cli_test(run_length_frank 2 "the run would be 130.5 s long \\(hops_in_place = 30, hops_forward = 30, max_runaway_hops = 20, tick = 1e-12 s\\)" run frank-hopping --out ${out} --set tick=1e-12)
monopod_cli_test(run_length_springy_tick 2 "the run would be 9.75 s long \\(gap = 0.5 s, t_track = 3.374 s, tick = 1e\\+308 s\\): shorter than one tick, should be at least one tick \\(tick <= 9.75 s\\)" run springy-leg --out ${out} --set tick=1e308)
monopod_cli_test(run_length_landing_map 2 "the run would make 6000000000008 simulations \\(cx_steps = 1e\\+06, speed_steps = 1e\\+06, 6 per cell, 8 at the base touchdown\\), should be at most 1e\\+05" run hosm-landing-map --out ${out} --set cx_steps=1000000 --set speed_steps=1000000)
monopod_cli_test(run_length_sweep 2 "--grid 'tick=1e-9:1e-8:2': the run would be 5 s long .*should be at most 1e\\+07; every run with it would fail" sweep damped-oscillator --out ${out}/sw-length --grid tick=1e-9:1e-8:2)
# Config files: limits before parsing (depth, size, key parts), no device, no folder.
set(hostile ${CMAKE_CURRENT_BINARY_DIR}/hostile)
file(MAKE_DIRECTORY ${hostile})
string(REPEAT "[" 10000 deep)
file(WRITE ${hostile}/deep_arrays.toml "reference = ${deep}\n")
monopod_cli_test(config_toml_deep 2 "deep_arrays.toml:1: nested more than 32 levels deep, should be at most 32" run damped-oscillator --config ${hostile}/deep_arrays.toml --print-config)
string(REPEAT "{a=" 100000 deep)
file(WRITE ${hostile}/deep_tables.toml "reference = ${deep}\n")
monopod_cli_test(config_toml_deep_inline 2 "deep_tables.toml:1: nested more than 32 levels deep" run damped-oscillator --config ${hostile}/deep_tables.toml --print-config)
string(REPEAT "a." 100000 parts)
file(WRITE ${hostile}/dotted.toml "[${parts}a]\nx = 1\n")
monopod_cli_test(config_toml_dotted_header 2 "dotted.toml:1: a dotted key of more than 32 parts, should be at most 32" run damped-oscillator --config ${hostile}/dotted.toml --print-config)
string(REPEAT "[" 100000 deep)
file(WRITE ${hostile}/deep_arrays.json "{\"reference\": ${deep}}")
monopod_cli_test(config_json_deep_arrays 2 "deep_arrays.json:1: nested more than 32 levels deep" run damped-oscillator --config ${hostile}/deep_arrays.json --print-config)
string(REPEAT "{\"a\":" 100000 deep)
file(WRITE ${hostile}/deep_objects.json "${deep}")
monopod_cli_test(config_json_deep_objects 2 "deep_objects.json:1: nested more than 32 levels deep" run damped-oscillator --config ${hostile}/deep_objects.json --print-config)
string(REPEAT "# a comment line of the config file\n" 30000 big)
file(WRITE ${hostile}/big.toml "${big}")
monopod_cli_test(config_too_large 2 "big.toml' is larger than 1048576 bytes, should be at most that" run damped-oscillator --config ${hostile}/big.toml --print-config)
# Bytes that are not UTF-8 inside a multi-line literal string: toml11 read past its buffer
# (found by fuzz_config_file; the input is in its corpus). Refused before parsing.
configure_file(${PROJECT_SOURCE_DIR}/tests/fuzz/corpus/config_file/toml11_ml_literal_invalid_utf8
               ${hostile}/invalid_utf8.toml COPYONLY)
monopod_cli_test(config_invalid_utf8 2 "invalid_utf8.toml:3: a byte that is not UTF-8, should be UTF-8 text" run damped-oscillator --config ${hostile}/invalid_utf8.toml --print-config)
file(CREATE_LINK /dev/zero ${hostile}/zero.toml SYMBOLIC)
monopod_cli_test(config_device 2 "zero.toml' is not a regular file \\(a device or a pipe\\), should be a file" run damped-oscillator --config ${hostile}/zero.toml --print-config)
file(MAKE_DIRECTORY ${hostile}/folder.toml)
monopod_cli_test(config_folder 2 "folder.toml' is a folder, should be a file" run damped-oscillator --config ${hostile}/folder.toml --print-config)
# Sweeps: threads, samples, counts that would wrap, the same axis twice.
monopod_cli_test(sweep_threads 2 "--threads 200000, should be in \\[1, 1024\\]" sweep damped-oscillator --out ${out}/sw --grid kp=1:2:2 --threads 200000)
monopod_cli_test(sweep_samples 2 "--samples 100000000, should be in \\[1, 1e\\+07\\]" sweep damped-oscillator --out ${out}/sw --random kp=0:1 --samples 100000000)
monopod_cli_test(sweep_count_wraps 2 "sweep: 65536 x 65536 x 65536 x 65536 = 18446744073709551616 runs, should be at most 1e\\+07" sweep damped-oscillator --out ${out}/sw --grid kp=0:1:65536 --grid kd=0:1:65536 --grid reference=0:1:65536 --grid duration=1:2:65536)
monopod_cli_test(sweep_count_large 2 "sweep: 1000000 x 1000000 x 1000000 x 1000000 = 1e\\+24 runs" sweep damped-oscillator --out ${out}/sw --grid kp=0:1:1e6 --grid kd=0:1:1e6 --grid reference=0:1:1e6 --grid duration=1:2:1e6)
monopod_cli_test(sweep_axis_twice 2 "'kp=5:6:2' sweeps 'kp' again \\('kp=1:2:2' sweeps it already\\), should be swept by one --grid or --random" sweep damped-oscillator --out ${out}/sw --grid kp=1:2:2 --grid kp=5:6:2)
# Silent wrong numbers: right, or refused.
monopod_cli_test(overdamped_closed_form 0 "max error 0.018[0-9]* m" run damped-oscillator --out ${out}/overdamped --set kd=10 --set tick=0.2)
# At and next to critical damping (c = 2 sqrt(k m): kd = 7.8) the closed form is continuous:
# RK4 at 1 ms agrees with it to below 1e-10 m on all three branches.
foreach(kd 7.7999999 7.8 7.8000001)
  monopod_cli_test(critical_damping_${kd} 0 "max error [0-9.]+e-1[0-9] m" run damped-oscillator --out ${out}/critical --quiet --set kd=${kd})
endforeach()
monopod_cli_test(first_fault_time 1 "damped-oscillator failed: .* at t = 0.001 s in the run phase" run damped-oscillator --out ${out}/first-fault --set kp=1e300)
file(WRITE ${hostile}/huge_unsigned.json "{\"reference\": 18446744073709551615}")
monopod_cli_test(config_json_unsigned 0 "\nreference = 18446744073709551616.0  #" run damped-oscillator --config ${hostile}/huge_unsigned.json --print-config)
file(WRITE ${hostile}/int_wrap.toml "hops_in_place = 4294967297\n")
monopod_cli_test(config_toml_int_wrap 2 "int_wrap.toml:1: hops_in_place = 4294967297, should be an integer from -2147483648 to 2147483647" run frank-hopping --config ${hostile}/int_wrap.toml --print-config)
file(WRITE ${hostile}/int_wrap.json "{\"hops\": 4294967298}")
monopod_cli_test(config_json_int_wrap 2 "int_wrap.json: hops = 4294967298, should be an integer from -2147483648 to 2147483647" run frank-step-length --config ${hostile}/int_wrap.json --print-config)
monopod_cli_test(inspect_nonfinite 2 "inspect springy-dip: .* is not a finite number at --q '0,0,0.54,0,0' --dq '1e200,0,0,0,0', should be finite" inspect springy-dip --q 0,0,0.54,0,0 --dq 1e200,0,0,0,0)
monopod_cli_test(balance_point_nonfinite 2 "balance-point springy-dip: .* is not a finite number at --qa 0 --set 'g=1e-320', should be finite" balance-point springy-dip --qa 0 --set g=1e-320)
monopod_cli_test(sweep_fixed_refused 2 "sweep damped-oscillator: the first run is refused \\(kp = -1 \\(N/m\\), should be >= 0\\); every run would fail" sweep damped-oscillator --out ${out}/sw --grid kd=1:2:2 --set kp=-1)
monopod_cli_test(sweep_grid_refused 2 "--grid 'integrator=0:1:2': malformed value '0' for integrator, should be one of dormand_prince54, trapezoidal, esdirk32; every run with it would fail" sweep springy-leg --out ${out}/sw --grid integrator=0:1:2)
monopod_cli_test(sweep_random_integer_refused 2 "--random 'hops_in_place=1:3': malformed value .* for hops_in_place.*; every run with it would fail" sweep frank-hopping --out ${out}/sw --random hops_in_place=1:3)
monopod_cli_test(sweep_grid_value_refused 2 "--grid 'kp=-1:1:3': kp = -1 \\(N/m\\), should be >= 0; every run with it would fail" sweep damped-oscillator --out ${out}/sw --grid kp=-1:1:3)
# Derived quantities checked before the run, naming the user's parameter.
monopod_cli_test(balance_refused 2 "the robot cannot balance over the command's range qa in \\[-1.3, 1.3\\] rad \\(K = 1e-09 N/m\\): no static balance with a finite, positive Tc there" run springy-leg --out ${out}/balance-refused --set K=1e-9)
monopod_cli_test(zero_bound 2 "zero = 1e\\+308 \\(rad/s\\), should be < 0" run springy-leg --out ${out}/zero-bound --set zero=1e308)
add_test(NAME cli:sweep_resume_checked COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:monopod_cli> -DOUT=${out}/sweep-resume
                                              -P ${CMAKE_CURRENT_SOURCE_DIR}/sweep_resume.cmake)
set_tests_properties(cli:sweep_resume_checked PROPERTIES LABELS unit)

# Messages: the user's text quoted on one line, escaped and cut.
file(WRITE ${hostile}/control.toml "integrator = \"\\u001b[31mred\\u0007\"\n")
monopod_cli_test(config_control_characters 2 "control.toml:1: integrator = \"\\\\x1b\\[31mred\\\\x07\", should be one of" run springy-leg --config ${hostile}/control.toml --print-config)
string(REPEAT "a" 50000 long)
file(WRITE ${hostile}/long.toml "integrator = \"${long}\"\n")
monopod_cli_test(config_long_string 2 "long.toml:1: integrator = \"a+\\.\\.\\.\", should be one of" run springy-leg --config ${hostile}/long.toml --print-config)

# One run owns its folder: stale files, manifest, a stopped run, a lock, run all (run_folder.sh).
add_test(NAME cli:run_folder COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_folder.sh $<TARGET_FILE:monopod_cli>
                                     ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(cli:run_folder PROPERTIES LABELS unit TIMEOUT 300)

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
# monopod sweep's map.png and report.html (sweep_report.cmake), with the report on; a
# --figure that is no summary figure is refused before any run.
add_test(NAME cli:sweep_report COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:monopod_cli> -DOUT=${out}/sweep-report
                                       -P ${CMAKE_CURRENT_SOURCE_DIR}/sweep_report.cmake)
set_tests_properties(cli:sweep_report PROPERTIES LABELS unit)
add_test(NAME cli:sweep_report_springy_leg
         COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:monopod_cli> -DOUT=${out}/sweep-report-springy-leg -DSPRINGY_LEG=ON
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/sweep_report.cmake)
set_tests_properties(cli:sweep_report_springy_leg PROPERTIES LABELS scenario)
monopod_cli_test(sweep_bad_figure 2 "--figure 'peak' is not a summary figure of damped-oscillator, accepted: final_position_m, "
                 sweep damped-oscillator --out ${out}/sw-figure --grid kp=1:2:2 --figure peak)
# A figure script that hangs is stopped (MONOPOD_PLOT_TIMEOUT), with its children; the run is kept.
monopod_cli_test(plot_timeout 0 "report.py did not finish in 1 s and was stopped \\(MONOPOD_PLOT_TIMEOUT sets the limit\\)" run damped-oscillator --out ${out}/plot_timeout --quiet --set duration=0.5)
set_tests_properties(cli:plot_timeout PROPERTIES TIMEOUT 60
                     ENVIRONMENT "MONOPOD_PLOTS_DIR=${CMAKE_CURRENT_SOURCE_DIR}/hanging_plots;MONOPOD_PLOT_TIMEOUT=1")
