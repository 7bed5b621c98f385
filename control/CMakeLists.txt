# CoP feedback (seed 001 eq 1-8) and its optional seed 002 filter. Pure: no states/, drivers/,
# sim/ or I/O; header-only use of config/profile.hpp's plain structs (no config library link).
add_library(stance_control STATIC
  ann_pd_inputs.cpp
  butterworth.cpp
  cop_controller.cpp
  cop_measurement.cpp
  feedforward_network.cpp
  pid.cpp
)
target_link_libraries(stance_control PUBLIC stance_core stance_warnings)
# Seed 000's ANN-PD network (feedforward_network.hpp) is Eigen in its interface.
target_link_libraries(stance_control PUBLIC Eigen3::Eigen)
