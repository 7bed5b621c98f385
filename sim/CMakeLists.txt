# The simulated subject (design.md "Simulated subject", rung 1: the two-plane model) and the
# simulated drivers behind drivers/interfaces.hpp.
add_library(stance_sim STATIC
  actuator.cpp
  anthropometry.cpp
  body_pose.cpp
  coronal.cpp
  ground_reaction.cpp
  joint_moments.cpp
  knee.cpp
  muscle.cpp
  muscle_table.cpp
  noise.cpp
  sagittal.cpp
  joint_sensor_delay.cpp
  sim_drivers.cpp
  subject.cpp
  subject_sensors.cpp
  upper_extremity.cpp
  world.cpp
  world_posture.cpp
  world_sensors.cpp
  world_transfer.cpp)
# config/profile.hpp's plain structs only, header use; stance_config is linked for
# Profile::erect_index() and friends, which live in config/profile.cpp.
target_link_libraries(stance_sim PUBLIC stance_drivers stance_core stance_config stance_warnings)

