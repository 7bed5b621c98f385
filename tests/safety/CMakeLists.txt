stance_add_test(test_safety
  SOURCES
    test_interlock.cpp
    test_invariants.cpp
    test_fault_policy.cpp
    test_sensor_checks.cpp
    test_plausibility.cpp
    test_stimulator_checks.cpp
    test_pre_stand.cpp
    test_monitor.cpp
    test_watchdog.cpp
    test_safety_config.cpp
  LIBS stance_safety stance_safety_config
  LABELS unit)

# Randomised sequences: through the pure tick (supervisor, controller, checks, interlock),
# and through the real ControlLoop on fake drivers.
stance_add_test(test_safety_randomised
  SOURCES test_randomised.cpp pure_rig.cpp random_inputs.cpp
  LIBS stance_safety stance_states stance_control stance_config
  LABELS unit)
if(TARGET stance_app)
  stance_add_test(test_safety_loop
    SOURCES test_loop_randomised.cpp test_loop_joint_mode.cpp loop_rig.cpp random_inputs.cpp
    LIBS stance_app
    LABELS unit)
endif()

# Real threads and the monotonic clock: also run under ThreadSanitizer (ctest -L threads).
stance_add_test(test_safety_threads
  SOURCES test_watchdog_thread.cpp
  LIBS stance_safety_watchdog_thread
  LABELS threads)
if(TARGET stance_app)
  stance_add_test(test_safety_loop_threads
    SOURCES test_loop_watchdog_thread.cpp
    LIBS stance_app stance_safety_watchdog_thread
    LABELS threads)
endif()
