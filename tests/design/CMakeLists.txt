stance_add_test(test_design
  SOURCES test_problem_file.cpp test_tune_evolution.cpp test_cop_objective.cpp
  LIBS stance_design
  LABELS unit)

# The executable as a user runs it: exit codes, messages, files; the CoP objective on a short
# evaluation set (one posture, one direction, two pulls).
stance_add_test(test_design_cli SOURCES test_tune_cli.cpp LIBS stance_design LABELS integration)
add_dependencies(test_design_cli stance-design)
target_compile_definitions(test_design_cli PRIVATE STANCE_DESIGN_EXE="$<TARGET_FILE:stance-design>")

# The 2-gain sub-problem against a coarse grid of the same objective (~30 s in Release).
stance_add_test(test_design_grid SOURCES test_tune_grid.cpp LIBS stance_design LABELS slow)
