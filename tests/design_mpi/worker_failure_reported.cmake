# ctest driver (cmake -P): a failure on a worker rank reaches rank 0 with its message, and
# the MPI job ends with a non-zero exit code instead of waiting (issue 12 §3).
#   -DPROBE=path -DMPIEXEC=path -DNP=n -DWORK_DIR=dir -DPROBE_ARGS=... -DEXPECT=regex
foreach(var PROBE MPIEXEC NP WORK_DIR PROBE_ARGS EXPECT)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "worker_failure_reported.cmake needs -D${var}=...")
  endif()
endforeach()
file(MAKE_DIRECTORY "${WORK_DIR}")
set(out_file "${WORK_DIR}/failure.txt")
file(REMOVE "${out_file}")
separate_arguments(args UNIX_COMMAND "${PROBE_ARGS}")
execute_process(
  COMMAND "${MPIEXEC}" --allow-run-as-root --oversubscribe -np ${NP}
          "${PROBE}" --out "${out_file}" ${args}
  RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err
  TIMEOUT 60)
if(result MATCHES "timeout")
  message(FATAL_ERROR "the MPI job hung (${result}):\n${out}\n${err}")
endif()
if(result EQUAL 0)
  message(FATAL_ERROR "the MPI job exited 0 although a worker failed:\n${out}\n${err}")
endif()
if(NOT err MATCHES "mpi_bfe_probe \\(rank 0\\): MPI batch evaluation failed: ${EXPECT}")
  message(FATAL_ERROR "rank 0 did not report the worker's failure /${EXPECT}/:\n${out}\n${err}")
endif()
if(EXISTS "${out_file}")
  message(FATAL_ERROR "a failed run wrote its result ${out_file}")
endif()
message(STATUS "exit ${result}, rank 0 reported:\n${err}")
