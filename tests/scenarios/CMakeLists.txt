# Fault injection unit tests (sim/fault_injection/).
stance_add_test(test_fault_injection
  SOURCES test_fault_spec.cpp test_fault_injector.cpp
  LIBS stance_fault_injection stance_safety stance_config
  LABELS unit)

# Scenario files: parsing, validation and judging (app/scenario_*).
stance_add_test(test_scenario_file
  SOURCES test_scenario_file.cpp test_scenario_checks.cpp test_scenario_runner.cpp
  LIBS stance_app
  LABELS unit)

# Issue 13 "Bad input": the 3-D subject's engine fault end to end, through `stance scenario
# --record` in a process of its own (a crash would show as one); about a second.
stance_add_test(test_subject_engine_fault
  SOURCES test_subject_engine_fault.cpp
  LIBS stance_app
  LABELS integration)
add_dependencies(test_subject_engine_fault stance)
target_compile_definitions(test_subject_engine_fault PRIVATE STANCE_EXE="$<TARGET_FILE:stance>")

# Every shipped scenario file is one ctest (label `scenario`): `stance scenario FILE` must exit 0.
file(GLOB stance_scenario_files CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/config/scenarios/*.toml")
foreach(file IN LISTS stance_scenario_files)
  get_filename_component(name "${file}" NAME_WE)
  add_test(NAME scenario.${name} COMMAND stance scenario "${file}")
  set_tests_properties(scenario.${name} PROPERTIES LABELS scenario)
endforeach()

# Scenarios with a deliberately wrong expectation: the runner must fail them, with exit status
# 1 and the FAIL line of that expectation (expect_scenario_failure.cmake). Each file says which
# expectation is wrong in a `# expected failure: expect[N]` comment.
file(GLOB stance_failing_scenarios CONFIGURE_DEPENDS
     "${PROJECT_SOURCE_DIR}/config/scenarios/expected_failures/*.toml")
foreach(file IN LISTS stance_failing_scenarios)
  get_filename_component(name "${file}" NAME_WE)
  file(STRINGS "${file}" marker REGEX "^# expected failure: expect\\[[0-9]+\\]")
  if(NOT marker)
    message(FATAL_ERROR "${file}: no '# expected failure: expect[N]' line says which expectation is wrong")
  endif()
  string(REGEX MATCH "expect\\[[0-9]+\\]" which "${marker}")
  string(REPLACE "[" "\\[" which_regex "${which}")
  string(REPLACE "]" "\\]" which_regex "${which_regex}")
  add_test(NAME scenario_expected_failure.${name}
           COMMAND ${CMAKE_COMMAND} -DSTANCE_EXE=$<TARGET_FILE:stance> -DSCENARIO=${file}
                   "-DEXPECT_FAIL=FAIL  ${which_regex} "
                   -P "${CMAKE_CURRENT_SOURCE_DIR}/expect_scenario_failure.cmake")
  set_tests_properties(scenario_expected_failure.${name} PROPERTIES LABELS scenario)
endforeach()
