# CAN device simulators backed by the simulated subject: the stimulator, the CiA 402 actuator
# drives, the sensor node, the e-stop node; in-process for tests, stance-devsim on a real bus.
add_library(stance_can_devices STATIC
  device_simulators.cpp
  fault_schedule.cpp
  in_process_rig.cpp
  room.cpp
  sim_drive_node.cpp
  sim_node.cpp
  sim_sensor_node.cpp
  sim_stimulator_node.cpp
  stim_keepalive.cpp)
target_link_libraries(stance_can_devices PUBLIC stance_socketcan stance_sim stance_states
                      stance_config stance_core stance_warnings
                      PRIVATE stance_subjects)

# stance-devsim: the simulated devices on a real SocketCAN interface, paced in real time.
# --model is app/model_option.hpp's (header-only: CLI11 and sim/subject.hpp, no stance_app).
add_executable(stance-devsim devsim_main.cpp)
target_link_libraries(stance-devsim PRIVATE stance_can_devices stance_subjects CLI11::CLI11
                      stance_warnings)
