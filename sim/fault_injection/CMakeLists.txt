# Fault injection (issue 4): decorators around the simulated drivers, so neither the drivers
# nor the World change. Simulation only: the injector refuses drivers that are not simulated.
# The one fault that is not a decorator, subject_engine (issue 13), writes into the 3-D
# subject's MuJoCo state, hence MuJoCo here.
find_package(mujoco REQUIRED)
add_library(stance_fault_injection STATIC
  estop_button.cpp
  fault_injector.cpp
  fault_spec.cpp
  faulty_outputs.cpp
  faulty_sensors.cpp
  sensor_faults.cpp
  subject_engine_fault.cpp)
target_link_libraries(stance_fault_injection
  PUBLIC stance_sim stance_drivers stance_config stance_core stance_warnings
  PRIVATE fmt::fmt stance_sim_mujoco mujoco::mujoco)
