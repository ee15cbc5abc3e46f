# ctest helper: run COMMAND, check its exit code (0 or "nonzero") and that its
# combined output matches EXPECT_REGEX (if given). Both conditions must hold,
# which PASS_REGULAR_EXPRESSION alone would not check.
string(REPLACE "|" ";" COMMAND "${COMMAND}")
execute_process(COMMAND ${COMMAND} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err
                TIMEOUT 240)
set(all "${out}${err}")
message("${all}")
if(EXPECT_CODE STREQUAL "nonzero")
  if(code EQUAL 0)
    message(FATAL_ERROR "expected a non-zero exit, got 0")
  endif()
  if(NOT code MATCHES "^[0-9]+$")
    message(FATAL_ERROR "the command did not exit normally: ${code}")
  endif()
elseif(NOT code EQUAL 0)
  message(FATAL_ERROR "expected exit code 0, got ${code}")
endif()
if(EXPECT_REGEX AND NOT all MATCHES "${EXPECT_REGEX}")
  message(FATAL_ERROR "output does not match: ${EXPECT_REGEX}")
endif()
