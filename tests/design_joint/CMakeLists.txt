stance_add_test(test_design_joint
  SOURCES test_network_residual.cpp test_data_split.cpp test_fit_statistics.cpp test_network_training.cpp
          test_training_setup.cpp
  LIBS stance_design_joint
  LABELS unit)
