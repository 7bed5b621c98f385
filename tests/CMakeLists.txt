include(GoogleTest)

# One test executable per room; each room's tests live in tests/<room>/.
function(stance_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main stance_warnings)
  target_compile_definitions(${name} PRIVATE STANCE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             STANCE_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${T_LABELS}")
  if("threads" IN_LIST T_LABELS)
    set_property(GLOBAL APPEND PROPERTY STANCE_THREADS_TESTS ${name})
  endif()
endfunction()

foreach(sub core config control safety states protocol drivers sim sim_mujoco app design design_mpi design_identify design_calibrate design_delay_margin design_joint vm scenarios telemetry telemetry_display)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt")
    add_subdirectory(${sub})
  endif()
endforeach()

# The executables of the tests labelled `threads`: all that the ThreadSanitizer stage of
# scripts/test builds (cmake --build build-tsan --target threads_tests).
get_property(stance_threads_tests GLOBAL PROPERTY STANCE_THREADS_TESTS)
add_custom_target(threads_tests DEPENDS ${stance_threads_tests})
