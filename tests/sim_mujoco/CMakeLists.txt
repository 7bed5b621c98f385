find_package(mujoco REQUIRED)
# Rung 2, the 3-D subject on MuJoCo (issue 13). Each test stands the model for a few simulated
# seconds; the whole binary takes seconds in Release.
stance_add_test(test_sim_mujoco
  SOURCES
    test_joint_sensors.cpp
    test_mujoco_conventions.cpp
    test_mujoco_moment_arms.cpp
    test_mujoco_muscles.cpp
    test_mujoco_perturbations.cpp
    test_mujoco_statics.cpp
    test_mujoco_subject.cpp
    test_rise_settle.cpp
  LIBS stance_subjects stance_sim_mujoco stance_sim stance_safety stance_config mujoco::mujoco
  LABELS unit)

# The same `stance run` on both rungs (app::run_session): a few seconds.
stance_add_test(test_rung_agreement
  SOURCES test_rung_agreement.cpp
  LIBS stance_app
  LABELS unit)
