# Runs `stance scenario FILE` on a scenario with a deliberately wrong expectation and passes
# only when the runner fails it the right way: exit status 1 (not 0, not a crash, not 2 for an
# invalid file), the FAIL line of the wrong expectation, and the FAIL verdict. A WILL_FAIL test
# would also pass on a crash or a typo in the file; this does not.
#   cmake -DSTANCE_EXE=... -DSCENARIO=... -DEXPECT_FAIL=<regex of the FAIL line> -P this file
foreach(var STANCE_EXE SCENARIO EXPECT_FAIL)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "expect_scenario_failure.cmake: -D${var}=... is required")
  endif()
endforeach()
execute_process(COMMAND "${STANCE_EXE}" scenario "${SCENARIO}"
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT status EQUAL 1)
  message(FATAL_ERROR "expected exit status 1 (an expectation failed), got '${status}'")
endif()
if(NOT out MATCHES "${EXPECT_FAIL}")
  message(FATAL_ERROR "the output has no line matching '${EXPECT_FAIL}'")
endif()
if(NOT out MATCHES "result: FAIL")
  message(FATAL_ERROR "the output has no 'result: FAIL' verdict")
endif()
