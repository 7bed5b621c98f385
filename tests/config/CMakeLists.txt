stance_add_test(test_config
  SOURCES test_profile_errors.cpp test_limits_and_paths.cpp test_shipped_profiles.cpp test_write_profile.cpp test_model_keys.cpp
    test_joint_sensor_keys.cpp test_control_mode_keys.cpp
  LIBS stance_config
  LABELS unit)

# config::identity_hash (issue 12 §1): the recording sidecar's and [provenance]'s subject check.
stance_add_test(test_identity_hash SOURCES test_identity_hash.cpp LIBS stance_config LABELS unit)

# Seed 000's reconstructed subject (config/subjects/seed000.toml) and perturbation set
# (config/perturbations/seed000.toml, config/perturbation_set.hpp).
stance_add_test(test_seed000_config
  SOURCES test_seed000_profile.cpp test_perturbation_set.cpp
  LIBS stance_config
  LABELS unit)

# Seed 000's ANN-PD configuration (issue 14): the network file (config/joint_network_file.hpp)
# and the [joint_feedback] profile keys.
stance_add_test(test_joint_network_config
  SOURCES test_joint_network_file.cpp test_joint_feedback_keys.cpp
  LIBS stance_config stance_sha256
  LABELS unit)
