# CoP feedback (seed 001 eq 1-8) and its optional seed 002 filter; seed 002's ankle PD and PD +
# gravity compensation with control's own body model and muscle allocation. Pure: no states/,
# drivers/, sim/ or I/O; header-only use of config/profile.hpp's plain structs (no config library
# link) and of core/'s shared tables.
add_library(stance_control STATIC
  ankle_pd.cpp
  ann_pd_inputs.cpp
  body_model.cpp
  butterworth.cpp
  cop_controller.cpp
  cop_measurement.cpp
  feedforward_network.cpp
  muscle_allocation.cpp
  pd_gravity.cpp
  pid.cpp
)
target_link_libraries(stance_control PUBLIC stance_core stance_warnings)
# Seed 000's ANN-PD network (feedforward_network.hpp) is Eigen in its interface.
target_link_libraries(stance_control PUBLIC Eigen3::Eigen)
