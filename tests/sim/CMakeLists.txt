stance_add_test(test_sim
  SOURCES
    test_balance.cpp
    test_control_authority.cpp
    test_determinism.cpp
    test_equilibrium.cpp
    test_model_parameters.cpp
    test_models.cpp
    test_perturbation.cpp
    test_sim_drivers.cpp
    test_sway_and_walker.cpp
    test_transfer.cpp
  LIBS stance_sim stance_safety stance_config
  LABELS unit)
