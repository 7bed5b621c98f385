# CAN bus (SocketCAN and in-process), CANopen / CiA 402 codecs, stance's device profiles and
# the CAN drivers behind drivers/interfaces.hpp (design.md: drivers/socketcan/).
add_library(stance_socketcan STATIC
  bus_load.cpp
  bus_state.cpp
  can_actuator.cpp
  can_bus.cpp
  can_driver_set.cpp
  can_endpoint.cpp
  can_estop.cpp
  can_frame.cpp
  can_master.cpp
  can_sensors.cpp
  can_stimulator.cpp
  candump_format.cpp
  canopen.cpp
  canopen_emcy.cpp
  canopen_sdo.cpp
  cia402.cpp
  controller_state.cpp
  estop_protocol.cpp
  heartbeat_monitor.cpp
  in_process_bus.cpp
  network_layout.cpp
  node_link.cpp
  protocol_decoder.cpp
  sdo_channel.cpp
  sdo_client.cpp
  sensor_protocol.cpp
  socketcan_bus.cpp
  stim_protocol.cpp)
target_link_libraries(stance_socketcan PUBLIC stance_drivers stance_safety stance_config stance_core
                      stance_warnings)

# stance-candecode: a candump -L log checked against docs/can_protocol.md (used in the VM test).
add_executable(stance-candecode candecode_main.cpp)
target_link_libraries(stance-candecode PRIVATE stance_socketcan stance_config CLI11::CLI11
                      stance_warnings)
