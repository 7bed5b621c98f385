# The subject's CoP target display (seed 001 Fig. 2c): a pure OpenCV renderer of a plain
# DisplayState, JPEG encoding for the JPEG frame topic, and the stance-display executable.
# The library has no DDS: the telemetry room converts its IDL types to DisplayState (and
# renders JPEG frames with it); only the stance-display executable subscribes, through
# stance_telemetry. Added by telemetry/CMakeLists.txt after stance_telemetry.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs highgui)

add_library(stance_display STATIC
  display_loop.cpp
  display_state.cpp
  display_state_json.cpp
  frame_writer.cpp
  jpeg.cpp
  layout.cpp
  render.cpp
  replay_source.cpp
  window_sink.cpp)
# OpenCV's headers are system headers here so -Werror applies to our code only.
target_include_directories(stance_display SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(stance_display PUBLIC
  stance_core ${OpenCV_LIBS} nlohmann_json::nlohmann_json stance_warnings)

add_executable(stance-display main.cpp dds_display_source.cpp)
target_link_libraries(stance-display PRIVATE
  stance_display stance_telemetry CLI11::CLI11 stance_warnings)
