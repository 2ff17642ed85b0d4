# cmake -DCMD="prog;arg;..." -DEXPECT=regex [-DEXPECT_RC=N] [-DONE_LINE=ON] -P expect_error.cmake
# Passes when the command exits normally with a non-zero code (EXPECT_RC when given) and its
# stderr matches EXPECT; with ONE_LINE, stderr must also be exactly one line (the project's
# rule for bad input: one line that names it).
execute_process(COMMAND ${CMD} RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
if(NOT rc MATCHES "^[0-9]+$")
  message(FATAL_ERROR "did not exit normally (${rc}); stderr: ${err}")
endif()
if(rc EQUAL 0)
  message(FATAL_ERROR "exit code 0, expected non-zero; stderr: ${err}")
endif()
if(DEFINED EXPECT_RC AND NOT rc STREQUAL "${EXPECT_RC}")
  message(FATAL_ERROR "exit code '${rc}', expected ${EXPECT_RC}; stderr: ${err}")
endif()
if(ONE_LINE)
  string(REGEX MATCHALL "\n" newlines "${err}")
  list(LENGTH newlines lines)
  if(NOT lines EQUAL 1 OR NOT err MATCHES "\n$")
    message(FATAL_ERROR "stderr is not one line (${lines} newlines): ${err}")
  endif()
endif()
if(NOT err MATCHES "${EXPECT}")
  message(FATAL_ERROR "stderr does not match '${EXPECT}': ${err}")
endif()
