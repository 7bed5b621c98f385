# Baseline-only calibration of the simulated subject's strengths (issue 12 §4).
add_library(stance_design_calibrate STATIC
  baseline_standing.cpp baseline_calibration.cpp calibrate_command.cpp)
target_link_libraries(stance_design_calibrate PUBLIC stance_design stance_app stance_config CLI11::CLI11 fmt::fmt
  stance_warnings)
target_link_libraries(stance-design PRIVATE stance_design_calibrate)
