# Minimal for the identify branch's own build; replaced by wip-tune's at merge.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/identify/CMakeLists.txt)
  add_subdirectory(identify)
endif()
add_executable(stance-design main.cpp)
target_link_libraries(stance-design PRIVATE stance_design_identify CLI11::CLI11 stance_warnings)
