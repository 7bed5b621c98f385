stance_add_test(test_states
  SOURCES
    test_command_parse.cpp
    test_decision.cpp
    test_supervisor_config.cpp
    test_command_matrix.cpp
    test_commands.cpp
    test_events.cpp
    test_faults.cpp
    test_setpoint.cpp
    test_safety_basics.cpp
    test_controller_command.cpp
  LIBS stance_states
  LABELS unit)
