# Fault injection (issue 4): decorators around the simulated drivers, so neither the drivers
# nor the World change. Simulation only: the injector refuses drivers that are not simulated.
add_library(stance_fault_injection STATIC
  estop_button.cpp
  fault_injector.cpp
  fault_spec.cpp
  faulty_outputs.cpp
  faulty_sensors.cpp
  sensor_faults.cpp)
target_link_libraries(stance_fault_injection
  PUBLIC stance_sim stance_drivers stance_config stance_core stance_warnings
  PRIVATE fmt::fmt)
