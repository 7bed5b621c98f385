# stance-design identify: fit the simulated subject's free parameters to one recording.
find_package(Ceres REQUIRED)
add_library(stance_design_identify STATIC
  recorded_session.cpp
  recording_columns.cpp
  confidence.cpp
  fit_parameters.cpp
  identify_command.cpp
  identification.cpp
  least_squares_fit.cpp
  delay_search.cpp
  replay.cpp
  replay_cost.cpp
  residuals.cpp)
target_link_libraries(stance_design_identify PUBLIC
  stance_app stance_sim stance_control stance_config stance_core Ceres::ceres fmt::fmt CLI11::CLI11
  stance_warnings)
target_link_libraries(stance-design PRIVATE stance_design_identify)
