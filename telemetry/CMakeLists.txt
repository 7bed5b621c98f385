# Telemetry over Fast DDS (issue 5): IDL types compiled by fastddsgen at build time, the
# publisher the control loop offers its ticks to, the subscriber API the monitor and the
# display use, and the stance-monitor / stance-command executables.
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_program(FASTDDSGEN fastddsgen REQUIRED)

# --- Generated types: nothing generated is committed; it lands in the build tree.
set(STANCE_TELEMETRY_IDL "${CMAKE_CURRENT_SOURCE_DIR}/idl/Telemetry.idl" CACHE INTERNAL "")
set(idl_out "${CMAKE_CURRENT_BINARY_DIR}/generated/telemetry/idl")
set(idl_generated
  "${idl_out}/Telemetry.h" "${idl_out}/Telemetry.cxx"
  "${idl_out}/TelemetryPubSubTypes.h" "${idl_out}/TelemetryPubSubTypes.cxx")
add_custom_command(
  OUTPUT ${idl_generated}
  COMMAND ${CMAKE_COMMAND} -E make_directory "${idl_out}"
  COMMAND ${FASTDDSGEN} -replace -d "${idl_out}" "${STANCE_TELEMETRY_IDL}"
  DEPENDS "${STANCE_TELEMETRY_IDL}"
  COMMENT "fastddsgen: telemetry/idl/Telemetry.idl"
  VERBATIM)
add_library(stance_telemetry_idl STATIC "${idl_out}/Telemetry.cxx" "${idl_out}/TelemetryPubSubTypes.cxx")
# Generated code is not ours to make warning-free under -Werror: it gets the usual warnings
# (so a regression is visible) but consumers see its headers as system headers.
target_compile_options(stance_telemetry_idl PRIVATE -Wall -Wextra)
target_include_directories(stance_telemetry_idl SYSTEM PUBLIC "${CMAKE_CURRENT_BINARY_DIR}/generated")
target_link_libraries(stance_telemetry_idl PUBLIC fastcdr fastrtps)

# --- Shared by every participant: config, topics and QoS, participants, conversions, readers.
add_library(stance_telemetry STATIC
  convert.cpp
  monitor_stats.cpp
  participant.cpp
  remote_commands.cpp
  security.cpp
  subscriber.cpp
  telemetry_config.cpp
  telemetry_csv.cpp
  topics.cpp)
target_link_libraries(stance_telemetry PUBLIC
  stance_telemetry_idl stance_states stance_config stance_safety stance_core
  tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json Threads::Threads stance_warnings)

# The display engineer's renderer (telemetry/display/) when it is there: the publisher then
# also serves JPEG frames of the display.
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/display/CMakeLists.txt")
  add_subdirectory(display)
endif()

# --- The controller's side: the publisher the loop offers to (with JPEG frames when the
# display renderer is there).
add_library(stance_telemetry_publisher STATIC
  launch.cpp
  telemetry_publisher.cpp
  display_frames.cpp)
target_link_libraries(stance_telemetry_publisher PUBLIC stance_telemetry stance_warnings)
if(TARGET stance_display)
  target_link_libraries(stance_telemetry_publisher PRIVATE stance_display)
  target_compile_definitions(stance_telemetry_publisher PRIVATE STANCE_TELEMETRY_HAVE_RENDERER=1)
endif()

add_executable(stance-monitor monitor_main.cpp)
target_link_libraries(stance-monitor PRIVATE stance_telemetry CLI11::CLI11 stance_warnings)

add_executable(stance-command command_main.cpp)
target_link_libraries(stance-command PRIVATE stance_telemetry CLI11::CLI11 stance_warnings)
