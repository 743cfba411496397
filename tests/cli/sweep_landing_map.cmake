# The HOSM landing map two ways over the same 3 x 2 grid (touchdown CoM offset x speed):
# hosm-landing-map's own loop and `monopod sweep hosm-spring-failure`; every cell and every
# spring-force variant must get the same class and fall time (scripts/landing_map_check.py),
# and scripts/sweep_map.py must draw the sweep's map.
# -DCLI=<monopod> -DPYTHON=<python3> -DCHECK=<landing_map_check.py> -DOUT=<scratch dir>
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT}/map)
execute_process(COMMAND ${CLI} run hosm-landing-map --out ${OUT}/map --quiet --set cx_steps=3 --set speed_steps=2
                        --set speed_min=4 --set speed_max=5
                RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "hosm-landing-map failed (${rc}): ${o}${e}")
endif()
execute_process(COMMAND ${CLI} sweep hosm-spring-failure --grid touchdown_speed=4:5:2 --grid touchdown_cx=-0.005:0.005:3
                        --set stop_at=2 --set rigid=false --set survival.enabled=false --quiet --out ${OUT}/sweep
                RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "sweep failed (${rc}): ${o}${e}")
endif()
execute_process(COMMAND ${PYTHON} ${CHECK} ${OUT}/map ${OUT}/sweep RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
if(NOT rc EQUAL 0 OR NOT o MATCHES "6 cells x 3 variants \\(hosm, unbroken, measured\\): 18 agree, 0 differ")
  message(FATAL_ERROR "sweep and hosm-landing-map disagree (${rc}): ${o}${e}")
endif()
get_filename_component(scripts ${CHECK} DIRECTORY)
execute_process(COMMAND ${PYTHON} ${scripts}/sweep_map.py ${OUT}/sweep --x touchdown_cx --y touchdown_speed
                        --variant variants.unbroken --figure fell_time_s --x-scale 1000 --png ${OUT}/map.png
                RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
if(NOT rc EQUAL 0 OR NOT EXISTS ${OUT}/map.png OR NOT o MATCHES "variants.unbroken: 6 runs: survived [0-6], fell [0-6], failed [0-6]")
  message(FATAL_ERROR "sweep_map.py failed (${rc}): ${o}${e}")
endif()
