# ctest driver (cmake -P): `mpirun -np NP stance-design tune` gives what one process gives
# (issue 12 §3): the same convergence CSV (every evaluation, parameters, objective,
# feasibility), byte for byte, and the same tuned gains.
#   -DDESIGN=path -DMPIEXEC=path -DNP=n -DWORK_DIR=dir -DPROBLEM=file
foreach(var DESIGN MPIEXEC NP WORK_DIR PROBLEM)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "tune_same_under_mpirun.cmake needs -D${var}=...")
  endif()
endforeach()
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

set(common tune --subject S1 --problem "${PROBLEM}" --seed 3)
execute_process(
  COMMAND ${CMAKE_COMMAND} -E env --unset=OMPI_COMM_WORLD_SIZE --unset=PMIX_RANK
          "${DESIGN}" ${common} --threads 1 --bfe thread
          --out "${WORK_DIR}/one.toml" --convergence "${WORK_DIR}/one.csv"
  RESULT_VARIABLE one_result OUTPUT_VARIABLE one_out ERROR_VARIABLE one_err TIMEOUT 300)
if(NOT one_result EQUAL 0)
  message(FATAL_ERROR "one-process tune failed (${one_result}):\n${one_out}\n${one_err}")
endif()
execute_process(
  COMMAND "${MPIEXEC}" --allow-run-as-root --oversubscribe -np ${NP}
          "${DESIGN}" ${common} --bfe mpi
          --out "${WORK_DIR}/mpi.toml" --convergence "${WORK_DIR}/mpi.csv"
  RESULT_VARIABLE mpi_result OUTPUT_VARIABLE mpi_out ERROR_VARIABLE mpi_err TIMEOUT 300)
if(NOT mpi_result EQUAL 0)
  message(FATAL_ERROR "mpirun -np ${NP} tune failed (${mpi_result}):\n${mpi_out}\n${mpi_err}")
endif()

file(READ "${WORK_DIR}/one.csv" one_csv)
file(READ "${WORK_DIR}/mpi.csv" mpi_csv)
if(NOT one_csv STREQUAL mpi_csv)
  message(FATAL_ERROR "mpirun -np ${NP} evaluated otherwise than one process:\n"
                      "one process:\n${one_csv}\nmpirun -np ${NP}:\n${mpi_csv}")
endif()
string(REGEX MATCH "\n12," has_all "${one_csv}")
if(NOT has_all)
  message(FATAL_ERROR "the convergence CSV does not hold the 12 evaluations:\n${one_csv}")
endif()
# The profiles differ only in [provenance] (date, command line): compare everything before it.
foreach(which one mpi)
  file(READ "${WORK_DIR}/${which}.toml" text)
  string(FIND "${text}" "[provenance]" at)
  if(at LESS 0)
    message(FATAL_ERROR "${which}.toml has no [provenance]")
  endif()
  string(SUBSTRING "${text}" 0 ${at} ${which}_body)
endforeach()
if(NOT one_body STREQUAL mpi_body)
  message(FATAL_ERROR "mpirun -np ${NP} wrote another profile than one process")
endif()
message(STATUS "mpirun -np ${NP}: the same 12 evaluations and the same tuned profile as one process")
