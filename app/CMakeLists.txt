# The composition root: everything the executables share, as a library the tests link too.
add_library(stance_app STATIC
  check_config_command.cpp
  command_script.cpp
  control_loop.cpp
  loop_watchdog.cpp
  motion_signals.cpp
  recorder.cpp
  recording_file.cpp
  recording_sidecar.cpp
  run_command.cpp
  scenario_checks.cpp
  scenario_command.cpp
  scenario_file.cpp
  scenario_runner.cpp
  session_summary.cpp
  sim_session.cpp
  status_line.cpp
  console_input.cpp
  realtime.cpp
  terminal.cpp
  tick_timing.cpp
  trial_command.cpp
  trial_runner.cpp)
target_link_libraries(stance_app PUBLIC
  stance_sim stance_subjects stance_states stance_control stance_safety stance_safety_config stance_safety_watchdog_thread
  stance_protocol stance_config
  stance_drivers stance_core fmt::fmt nlohmann_json::nlohmann_json Threads::Threads
  stance_warnings)
# `stance run --drivers can`: the CAN composition (drivers/socketcan/).
target_sources(stance_app PRIVATE can_session.cpp)
target_link_libraries(stance_app PUBLIC stance_socketcan)
# `stance run` publishes telemetry over DDS (telemetry/, issue 5).
target_link_libraries(stance_app PUBLIC stance_telemetry_publisher)
# `stance scenario`: fault injection (simulation only) and the scenario files' TOML.
target_link_libraries(stance_app PUBLIC stance_fault_injection PRIVATE tomlplusplus::tomlplusplus)

# The sidecar of every --record (app/recording_file.hpp): the version that recorded, and the
# SHA-256 of recordings.
target_compile_definitions(stance_app PRIVATE STANCE_VERSION="${PROJECT_VERSION}")
target_link_libraries(stance_app PRIVATE stance_sha256)

add_executable(stance main.cpp)
target_link_libraries(stance PRIVATE stance_app CLI11::CLI11 stance_warnings)
