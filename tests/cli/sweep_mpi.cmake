# monopod sweep --mpi under mpirun: (1) on 2 and on 3 ranks runs.csv is byte-identical to
# the single-process sweep's; (2) an MPI sweep restarted over a runs.csv cut short
# recomputes only what is missing and ends byte-identical; (3) a different sweep in the same
# folder is refused on every rank (exit non-zero, rank 0's message, no hang).
# -DCLI=<monopod> -DMPIEXEC=<mpirun> -DOUT=<scratch dir>
file(REMOVE_RECURSE ${OUT})
# The same sweep as sweep_cli.cmake: 24 runs of unequal cost, some of them failing.
set(args sweep damped-oscillator --grid kp=10:100:4 --grid tick=0.001:0.9:3 --random kd=0.1:5 --samples 2
         --set duration=1000 --quiet)
set(mpirun ${MPIEXEC} --oversubscribe)
execute_process(COMMAND ${CLI} ${args} --threads 1 --out ${OUT}/single RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "single-process sweep failed (${rc}): ${o}${e}")
endif()
file(READ ${OUT}/single/runs.csv single)
foreach(np 2 3)
  execute_process(COMMAND ${mpirun} -np ${np} ${CLI} ${args} --mpi --out ${OUT}/np${np}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e TIMEOUT 120)
  if(NOT rc EQUAL 0 OR NOT o MATCHES "24 runs \\(0 resumed\\) on ${np} ranks")
    message(FATAL_ERROR "mpirun -np ${np} sweep --mpi: expected '24 runs (0 resumed) on ${np} ranks', got (${rc}): ${o}${e}")
  endif()
  file(READ ${OUT}/np${np}/runs.csv m)
  if(NOT m STREQUAL single)
    message(FATAL_ERROR "runs.csv of mpirun -np ${np} differs from the single-process sweep's")
  endif()
endforeach()
# Resume under MPI: keep the header and the first 10 rows, rerun on 2 ranks.
execute_process(COMMAND head -n 11 ${OUT}/single/runs.csv OUTPUT_FILE ${OUT}/np2/runs.csv)
execute_process(COMMAND ${mpirun} -np 2 ${CLI} ${args} --mpi --out ${OUT}/np2
                RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e TIMEOUT 120)
if(NOT rc EQUAL 0 OR NOT o MATCHES "24 runs \\(10 resumed\\) on 2 ranks")
  message(FATAL_ERROR "resumed MPI sweep: expected '24 runs (10 resumed) on 2 ranks', got (${rc}): ${o}${e}")
endif()
file(READ ${OUT}/np2/runs.csv m)
if(NOT m STREQUAL single)
  message(FATAL_ERROR "a resumed MPI sweep's runs.csv differs from the single-process sweep's")
endif()
# Rank 0 refuses the folder; the other ranks stop too.
execute_process(COMMAND ${mpirun} -np 2 ${CLI} sweep damped-oscillator --grid kp=1:2:2 --mpi --out ${OUT}/np2 --quiet
                RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e TIMEOUT 60)
if(rc EQUAL 0 OR NOT e MATCHES "holds a different sweep")
  message(FATAL_ERROR "a different MPI sweep in the same folder was not refused (${rc}): ${o}${e}")
endif()
