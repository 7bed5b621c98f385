stance_add_test(test_config
  SOURCES test_profile_errors.cpp test_limits_and_paths.cpp test_shipped_profiles.cpp test_write_profile.cpp test_model_keys.cpp
  LIBS stance_config
  LABELS unit)
