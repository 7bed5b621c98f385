# The MPI batch evaluator (design/mpi/, issue 12 §3). Every test here is labelled `mpi`: the
# sanitizer stages leave them out (OpenMPI's runtime is not instrumented).
stance_add_test(design_mpi_tests
  SOURCES mpi_bfe_test.cpp
  LIBS stance_design_mpi
  LABELS mpi)

add_executable(mpi_bfe_probe mpi_bfe_probe.cpp)
target_link_libraries(mpi_bfe_probe PRIVATE stance_design_mpi stance_warnings)

if(NOT MPIEXEC_EXECUTABLE)
  message(WARNING "mpirun not found: the multi-rank MPI tests are not added")
  return()
endif()

# Inside containers OpenMPI's cross-memory attach fails; the tests set what issue 12 says to.
set(mpi_test_environment "OMPI_MCA_btl_vader_single_copy_mechanism=none")
set(mpi_work_dir "${CMAKE_CURRENT_BINARY_DIR}/runs")

# Same seed, same champion, byte for byte: no mpirun vs mpirun -np 2 and -np 3 (CI's); and
# three islands calling MpiBfe from their own threads at once.
function(mpi_same_result_test name np probe_args)
  add_test(NAME design_mpi.${name}
    COMMAND ${CMAKE_COMMAND} -DPROBE=$<TARGET_FILE:mpi_bfe_probe> -DMPIEXEC=${MPIEXEC_EXECUTABLE}
            -DNP=${np} -DWORK_DIR=${mpi_work_dir}/${name} "-DPROBE_ARGS=${probe_args}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/same_result_across_ranks.cmake)
  set_tests_properties(design_mpi.${name} PROPERTIES
    LABELS mpi TIMEOUT 180 PROCESSORS 2 ENVIRONMENT "${mpi_test_environment}")
endfunction()
mpi_same_result_test(same_champion_as_one_process_np2 2 "")
mpi_same_result_test(same_champion_as_one_process_np3 3 "")
mpi_same_result_test(same_island_champions_as_one_process_np3 3 "--islands 3")

# Failures on workers reach rank 0 and end the job non-zero, within the TIMEOUT.
function(mpi_failure_test name np probe_args expect)
  add_test(NAME design_mpi.${name}
    COMMAND ${CMAKE_COMMAND} -DPROBE=$<TARGET_FILE:mpi_bfe_probe> -DMPIEXEC=${MPIEXEC_EXECUTABLE}
            -DNP=${np} -DWORK_DIR=${mpi_work_dir}/${name} "-DPROBE_ARGS=${probe_args}"
            "-DEXPECT=${expect}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/worker_failure_reported.cmake)
  set_tests_properties(design_mpi.${name} PROPERTIES
    LABELS mpi TIMEOUT 90 PROCESSORS 2 ENVIRONMENT "${mpi_test_environment}")
endfunction()
mpi_failure_test(worker_exception_reaches_rank_0 3 "--fail-on-rank 2"
  "rank 2, decision vector [0-9]+ of the batch: planted failure on rank 2")
mpi_failure_test(different_problem_on_a_worker_is_refused 2 "--worker-dimension 3"
  "rank 1's problem has 3 variables and 1 fitness values, rank 0's 4 and 1")
mpi_failure_test(worker_that_never_serves_is_reported 3 "--worker-quits"
  "rank 1 is not serving batches")

# stance-design tune itself: a small tune under `mpirun -np 3` (what CI runs) gives the one
# process answer (issue 12 §3).
add_test(NAME design_mpi.tune_same_under_mpirun_np3
  COMMAND ${CMAKE_COMMAND} -DDESIGN=$<TARGET_FILE:stance-design> -DMPIEXEC=${MPIEXEC_EXECUTABLE}
          -DNP=3 -DWORK_DIR=${mpi_work_dir}/tune_np3
          -DPROBLEM=${CMAKE_CURRENT_SOURCE_DIR}/small_tune_problem.toml
          -P ${CMAKE_CURRENT_SOURCE_DIR}/tune_same_under_mpirun.cmake)
set_tests_properties(design_mpi.tune_same_under_mpirun_np3 PROPERTIES
  LABELS mpi TIMEOUT 600 PROCESSORS 2 ENVIRONMENT "${mpi_test_environment}")
