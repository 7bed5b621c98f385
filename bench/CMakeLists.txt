# Google Benchmark programs (speed is measured here, never asserted in timed tests).
# Other engineers: append your own add_executable(bench_<room> ...) blocks below this one.

add_executable(bench_control bench_control.cpp)
target_link_libraries(bench_control PRIVATE stance_control benchmark::benchmark stance_warnings)

add_executable(bench_app bench_app.cpp)
target_link_libraries(bench_app PRIVATE stance_app benchmark::benchmark stance_warnings)

# Telemetry's cost on the control thread: tick + offer with 0 and 4 stance-monitor processes.
# Run under scripts/netns-run so its DDS traffic stays off the network.
if(TARGET stance_telemetry_publisher)
  add_executable(bench_telemetry bench_telemetry.cpp)
  target_link_libraries(bench_telemetry PRIVATE
    stance_telemetry_publisher stance_app benchmark::benchmark stance_warnings)
  target_compile_definitions(bench_telemetry PRIVATE STANCE_MONITOR="$<TARGET_FILE:stance-monitor>")
  add_dependencies(bench_telemetry stance-monitor)
endif()

# The simulated subject: one physics step, and 60 s of standing in 10 ms ticks.
add_executable(bench_sim bench_sim.cpp)
target_link_libraries(bench_sim PRIVATE stance_subjects stance_sim_mujoco stance_sim stance_config benchmark::benchmark stance_warnings)
target_compile_definitions(bench_sim PRIVATE STANCE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The longest 10 ms control tick of a sit-to-stand on each rung (rung 2's rise settles a copy).
add_executable(bench_rise_tick bench_rise_tick.cpp)
target_link_libraries(bench_rise_tick PRIVATE stance_subjects stance_sim_mujoco stance_sim stance_config benchmark::benchmark stance_warnings)
target_compile_definitions(bench_rise_tick PRIVATE STANCE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# stance-design tune: one evaluation of cop_S1's full set, and evaluations/s with 1 and 2 threads.
if(TARGET stance_design)
  add_executable(bench_design bench_design.cpp)
  target_link_libraries(bench_design PRIVATE stance_design benchmark::benchmark stance_warnings)
  target_compile_definitions(bench_design PRIVATE STANCE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# Batch evaluation through the MPI batch evaluator (design/mpi/): launch under mpirun with 1, 2
# and 4 ranks to compare (the source says how).
if(TARGET stance_design_mpi)
  add_executable(bench_mpi bench_mpi.cpp)
  target_link_libraries(bench_mpi PRIVATE stance_design_mpi benchmark::benchmark stance_warnings)
endif()

# Seed 000's ANN-PD tick: eq 4 + the 9-22-16 network's forward pass (issue 14: < 20 us).
add_executable(bench_joint_network bench_joint_network.cpp)
target_link_libraries(bench_joint_network PRIVATE stance_control benchmark::benchmark stance_warnings)

# stance-design joint's training (seed 000 §II.D): Levenberg-Marquardt epochs of 9-22-16 on 4672 samples.
if(TARGET stance_design_joint)
  add_executable(bench_design_joint bench_design_joint.cpp)
  target_link_libraries(bench_design_joint PRIVATE stance_design_joint benchmark::benchmark stance_warnings)
endif()
