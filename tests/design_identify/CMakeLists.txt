stance_add_test(test_design_identify
  SOURCES test_replay.cpp test_identify_command.cpp
  LIBS stance_design_identify
  LABELS unit)
# Parameter recovery: hundreds of replays, out of the sanitizer stage.
stance_add_test(test_design_identify_recovery
  SOURCES test_recovery.cpp
  LIBS stance_design_identify
  LABELS slow)
