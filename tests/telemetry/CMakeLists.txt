# Telemetry tests. Unit tests (label unit) need no network. DDS tests (label dds) each run
# under scripts/netns-run: a fresh network namespace with only loopback and a private
# /dev/shm, so they neither see nor disturb any other DDS participant on the machine.
stance_add_test(test_telemetry_unit
  SOURCES test_telemetry_unit.cpp
  LIBS stance_telemetry
  LABELS unit)

# The control loop -> publisher queue with real threads; also under ThreadSanitizer.
stance_add_test(test_telemetry_queue
  SOURCES test_spsc_ring.cpp
  LIBS stance_warnings
  LABELS threads)

# A paced simulated session publishing telemetry: the publisher process the monitors watch.
add_executable(telemetry_test_publisher test_publisher_main.cpp)
target_link_libraries(telemetry_test_publisher PRIVATE
  stance_telemetry_publisher stance_app CLI11::CLI11 nlohmann_json::nlohmann_json stance_warnings)

find_program(STANCE_FASTDDSGEN fastddsgen REQUIRED)
set(netns_run "${PROJECT_SOURCE_DIR}/scripts/netns-run")

add_executable(test_telemetry_dds test_telemetry_dds.cpp test_publisher_inprocess.cpp)
target_link_libraries(test_telemetry_dds PRIVATE
  stance_telemetry_publisher stance_config nlohmann_json::nlohmann_json
  GTest::gtest GTest::gtest_main stance_warnings)
target_compile_definitions(test_telemetry_dds PRIVATE
  STANCE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  STANCE_BINARY_DIR="${PROJECT_BINARY_DIR}"
  STANCE_TEST_PUBLISHER="$<TARGET_FILE:telemetry_test_publisher>"
  STANCE_MONITOR="$<TARGET_FILE:stance-monitor>"
  STANCE_COMMAND="$<TARGET_FILE:stance-command>"
  STANCE_EXE="$<TARGET_FILE:stance>"
  STANCE_TELEMETRY_IDL="${STANCE_TELEMETRY_IDL}"
  FASTDDSGEN="${STANCE_FASTDDSGEN}"
  CMAKE_COMMAND="${CMAKE_COMMAND}")
add_dependencies(test_telemetry_dds telemetry_test_publisher stance-monitor stance-command stance)

# One ctest per case, each in its own namespace. The rate tests run alone: they measure loss,
# and a parallel test competing for the two cores would measure the machine instead.
function(stance_add_dds_test name filter timeout serial)
  add_test(NAME telemetry.${name}
           COMMAND ${netns_run} $<TARGET_FILE:test_telemetry_dds> --gtest_filter=${filter})
  set_tests_properties(telemetry.${name} PROPERTIES LABELS "dds" TIMEOUT ${timeout}
                                                    RUN_SERIAL ${serial})
endfunction()
stance_add_dds_test(inprocess "TelemetryPublisherInProcess.*" 120 FALSE)
stance_add_dds_test(monitor_100hz "Telemetry.MonitorInAnotherProcessAt100Hz" 180 TRUE)
stance_add_dds_test(monitor_1khz "Telemetry.MonitorInAnotherProcessAt1kHz" 180 TRUE)
stance_add_dds_test(late_monitor "Telemetry.LateMonitorGetsCurrentStateProfileAndRecentEvents" 120 FALSE)
stance_add_dds_test(fault_banner "Telemetry.MonitorAnnouncesAFaultAsItHappens" 120 FALSE)
stance_add_dds_test(stance_run "Telemetry.StanceRunPublishesByDefault" 120 FALSE)
stance_add_dds_test(stance_run_insecure "Telemetry.StanceRunRefusesRemoteCommandingWithoutSecurity" 60 FALSE)
stance_add_dds_test(fastddsgen_example "Telemetry.FastddsgenExampleSubscriberReceivesTelemetry" 900 FALSE)
stance_add_dds_test(security_commander "TelemetrySecurity.PermittedCommanderChangesTheState" 180 FALSE)
stance_add_dds_test(security_read_only "TelemetrySecurity.ReadOnlyMonitorReceivesTelemetryButCannotCommand" 180 FALSE)
stance_add_dds_test(security_unauthenticated "TelemetrySecurity.UnauthenticatedParticipantReceivesNothingAndCannotCommand" 180 FALSE)
stance_add_dds_test(refuse_insecure_commanding "TelemetrySecurity.RemoteCommandingWithoutSecurityRefusesToStart" 60 FALSE)
