# Seed 002's delay margins against independent computations (closed form, Pade roots,
# time-domain simulation), and `stance-design delay-margin` as a user runs it.
stance_add_test(test_design_delay_margin SOURCES test_delay_margin.cpp
  LIBS stance_design_delay_margin stance_control Eigen3::Eigen LABELS unit)
stance_add_test(test_design_delay_margin_cli SOURCES test_delay_margin_command.cpp
  LIBS nlohmann_json::nlohmann_json LABELS unit)
target_compile_definitions(test_design_delay_margin_cli PRIVATE
  STANCE_DESIGN_EXE="$<TARGET_FILE:stance-design>")
add_dependencies(test_design_delay_margin_cli stance-design)
