# CAN bus, CANopen / CiA 402 codecs, stance's device profiles (unit: in-process bus only).
if(TARGET stance_socketcan)
  stance_add_test(test_can_codecs
    SOURCES test_canopen_codecs.cpp test_cia402.cpp test_device_profiles.cpp
            test_candump_format.cpp test_can_bus.cpp test_bus_load.cpp test_keepalive.cpp
    LIBS stance_socketcan stance_can_devices
    LABELS unit)
endif()

# The CAN drivers against the simulated devices: in-process (unit) and on SocketCAN vcan0
# (label vcan: skipped where the kernel has no CAN, required in the VM with
# STANCE_REQUIRE_VCAN=1; see scripts/vm/README.md).
if(TARGET stance_can_devices)
  stance_add_test(test_can_scenarios
    SOURCES test_can_scenarios.cpp bench_in_process.cpp
    LIBS stance_can_devices stance_socketcan stance_safety stance_config
    LABELS unit)
  stance_add_test(test_can_scenarios_vcan
    SOURCES test_can_scenarios.cpp bench_vcan.cpp
    LIBS stance_can_devices stance_socketcan stance_safety stance_config Threads::Threads
    LABELS vcan)
endif()

# stance-devsim's command line (no bus needed: refusals happen before one is opened).
if(TARGET stance-devsim)
  stance_add_test(test_devsim_cli SOURCES test_devsim_cli.cpp LABELS integration)
  add_dependencies(test_devsim_cli stance-devsim)
  target_compile_definitions(test_devsim_cli PRIVATE STANCE_DEVSIM_EXE="$<TARGET_FILE:stance-devsim>")
endif()

# A whole session over the in-process CAN bus against the in-process simulated drivers.
if(TARGET stance_can_devices AND TARGET stance_app)
  stance_add_test(test_can_session
    SOURCES test_can_session.cpp
    LIBS stance_app stance_can_devices stance_socketcan
    LABELS unit)
endif()
