stance_add_test(test_app
  SOURCES test_console_input.cpp test_command_script.cpp test_session.cpp test_recorder.cpp
          test_trial.cpp test_tick_timing.cpp
  LIBS stance_app
  LABELS unit)

# The executable as a user runs it: exit codes, messages, files.
stance_add_test(test_cli SOURCES test_cli.cpp LIBS stance_app LABELS integration)
add_dependencies(test_cli stance)
target_compile_definitions(test_cli PRIVATE STANCE_EXE="$<TARGET_FILE:stance>")

# `stance check-config --model`: the chosen rung's own checks at load (issue 13, "Bad input").
stance_add_test(test_check_config_model SOURCES test_check_config_model.cpp LIBS stance_app LABELS integration)
add_dependencies(test_check_config_model stance)
target_compile_definitions(test_check_config_model PRIVATE STANCE_EXE="$<TARGET_FILE:stance>")

# Real pseudo-terminal, real-time pacing: the e-stop key without Enter.
stance_add_test(test_interactive SOURCES test_interactive.cpp LIBS util LABELS integration)
add_dependencies(test_interactive stance)
target_compile_definitions(test_interactive PRIVATE STANCE_EXE="$<TARGET_FILE:stance>")

# `stance run --paced`'s watchdog thread beside a simulated session: real threads, also run
# under ThreadSanitizer (ctest -L threads).
stance_add_test(test_loop_watchdog SOURCES test_loop_watchdog.cpp LIBS stance_app LABELS threads)

# A --record file and its sidecar, written by the executable and read back (issue 12 §1).
stance_add_test(test_recording_file SOURCES test_recording_file.cpp LIBS stance_app LABELS integration)
add_dependencies(test_recording_file stance)
target_compile_definitions(test_recording_file PRIVATE STANCE_EXE="$<TARGET_FILE:stance>"
                                                       STANCE_VERSION="${PROJECT_VERSION}")

# Issue 14's controller switch on the simulated subject, rung 1 and rung 2.
stance_add_test(test_controller_switch SOURCES test_controller_switch.cpp LIBS stance_app LABELS integration)
