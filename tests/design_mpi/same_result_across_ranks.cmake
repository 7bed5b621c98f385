# ctest driver (cmake -P): the probe's tune gives the same champion, byte for byte, without
# mpirun and under `mpirun -np NP`, and every worker rank evaluated a share (issue 12 §3).
#   -DPROBE=path -DMPIEXEC=path -DNP=n -DWORK_DIR=dir [-DPROBE_ARGS="--islands 3"]
foreach(var PROBE MPIEXEC NP WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "same_result_across_ranks.cmake needs -D${var}=...")
  endif()
endforeach()
file(MAKE_DIRECTORY "${WORK_DIR}")
separate_arguments(args UNIX_COMMAND "${PROBE_ARGS}")
set(serial "${WORK_DIR}/serial_np${NP}.txt")
set(parallel "${WORK_DIR}/mpirun_np${NP}.txt")
file(REMOVE "${serial}" "${parallel}")

# Without mpirun: MpiSession leaves MPI alone and MpiBfe evaluates serially, the reference.
# The launcher's variables are cleared in case ctest itself runs under mpirun.
execute_process(
  COMMAND ${CMAKE_COMMAND} -E env --unset=OMPI_COMM_WORLD_SIZE --unset=PMIX_RANK
          "${PROBE}" --out "${serial}" --seed 12 ${args}
  RESULT_VARIABLE serial_result OUTPUT_VARIABLE serial_out ERROR_VARIABLE serial_err
  TIMEOUT 60)
if(NOT serial_result EQUAL 0)
  message(FATAL_ERROR "serial probe failed (${serial_result}):\n${serial_out}\n${serial_err}")
endif()

execute_process(
  COMMAND "${MPIEXEC}" --allow-run-as-root --oversubscribe -np ${NP}
          "${PROBE}" --out "${parallel}" --seed 12 ${args}
  RESULT_VARIABLE mpi_result OUTPUT_VARIABLE mpi_out ERROR_VARIABLE mpi_err
  TIMEOUT 90)
if(NOT mpi_result EQUAL 0)
  message(FATAL_ERROR "mpirun -np ${NP} probe failed (${mpi_result}):\n${mpi_out}\n${mpi_err}")
endif()

file(READ "${serial}" serial_text)
file(READ "${parallel}" parallel_text)
if(NOT serial_text STREQUAL parallel_text)
  message(FATAL_ERROR "mpirun -np ${NP} gave another champion than one process:\n"
                      "one process:\n${serial_text}\nmpirun -np ${NP}:\n${parallel_text}")
endif()
if(NOT serial_text MATCHES "f 0x")
  message(FATAL_ERROR "the probe's champion file has no fitness line:\n${serial_text}")
endif()

# Each worker took part: a test where rank 0 evaluated everything would prove nothing.
math(EXPR last_worker "${NP} - 1")
foreach(worker RANGE 1 ${last_worker})
  if(NOT mpi_out MATCHES "rank ${worker} evaluated ([0-9]+) decision vectors")
    message(FATAL_ERROR "rank ${worker} did not report its evaluations:\n${mpi_out}")
  endif()
  if(CMAKE_MATCH_1 EQUAL 0)
    message(FATAL_ERROR "rank ${worker} evaluated no decision vector:\n${mpi_out}")
  endif()
endforeach()
message(STATUS "mpirun -np ${NP} and one process agree:\n${parallel_text}${mpi_out}")
