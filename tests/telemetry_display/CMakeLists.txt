# The display room is built from telemetry/CMakeLists.txt; without it there is nothing to test.
if(NOT TARGET stance_display)
  message(STATUS "tests/telemetry_display: stance_display is not built, skipping its tests")
  return()
endif()

stance_add_test(test_telemetry_display
  SOURCES test_layout.cpp test_render.cpp test_jpeg.cpp test_display_state_json.cpp
          test_frame_output.cpp test_display_loop.cpp
  LIBS stance_display
  LABELS unit)
# The end-to-end tests run the real executable headless.
add_dependencies(test_telemetry_display stance-display)
target_compile_definitions(test_telemetry_display PRIVATE
  STANCE_DISPLAY_EXE="$<TARGET_FILE:stance-display>")

# stance-display subscribed to a DisplayState published over DDS on 127.0.0.1.
stance_add_test(test_telemetry_display_dds
  SOURCES test_display_dds.cpp
  LIBS stance_display stance_telemetry
  LABELS integration)
add_dependencies(test_telemetry_display_dds stance-display)
target_compile_definitions(test_telemetry_display_dds PRIVATE
  STANCE_DISPLAY_EXE="$<TARGET_FILE:stance-display>")
