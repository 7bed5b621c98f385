# stance-design delay-margin: seed 002's pendulum loop and its delay margins (issue 14).
add_library(stance_design_delay_margin STATIC
  butterworth_response.cpp pendulum_loop.cpp delay_margin.cpp delay_margin_command.cpp)
target_link_libraries(stance_design_delay_margin PUBLIC
  stance_design stance_control stance_core CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json
  stance_warnings)
target_link_libraries(stance-design PRIVATE stance_design_delay_margin)
