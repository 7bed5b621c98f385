stance_add_test(test_control
  SOURCES test_butterworth.cpp test_cop_controller.cpp test_cop_measurement.cpp test_pid.cpp
          test_pw_law.cpp
  LIBS stance_control
  LABELS unit)
# The tick paths allocate nothing after construction: one binary, whose
# allocation_counter.cpp replaces the global operator new to count.
stance_add_test(test_control_alloc
  SOURCES allocation_counter.cpp test_control_alloc.cpp test_joint_pd_alloc.cpp test_network_alloc.cpp
  LIBS stance_control
  LABELS unit)
# Seed 002's joint feedback: control's body model, muscle allocation, PD + gravity, ankle PD.
stance_add_test(test_control_joint_pd
  SOURCES test_body_model.cpp test_muscle_allocation.cpp test_pd_gravity.cpp test_ankle_pd.cpp
  LIBS stance_control
  LABELS unit)

# Seed 000's ANN-PD pieces: eq 4, the static network, and their allocation-free tick path.
stance_add_test(test_ann_pd
  SOURCES test_ann_pd_inputs.cpp test_feedforward_network.cpp
  LIBS stance_control
  LABELS unit)
