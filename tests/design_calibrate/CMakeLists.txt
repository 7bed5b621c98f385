stance_add_test(test_design_calibrate SOURCES test_baseline_standing.cpp
  LIBS stance_design_calibrate LABELS unit)
stance_add_test(test_design_calibrate_cli SOURCES test_calibrate_command.cpp
  LIBS stance_config LABELS integration)
target_compile_definitions(test_design_calibrate_cli PRIVATE
  STANCE_DESIGN_EXE="$<TARGET_FILE:stance-design>")
add_dependencies(test_design_calibrate_cli stance-design)
