# cmake -DCMD="prog;arg;..." -DEXPECT_RC=N -DEXPECT=regex -P expect_one_line_error.cmake
# Passes when the command exits with EXPECT_RC and its stderr is exactly one line matching
# EXPECT (the project's rule for bad input: one line that names it, a non-zero exit).
execute_process(COMMAND ${CMD} RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
if(NOT rc STREQUAL "${EXPECT_RC}")
  message(FATAL_ERROR "exit code '${rc}', expected ${EXPECT_RC}; stderr: ${err}")
endif()
string(REGEX MATCHALL "\n" newlines "${err}")
list(LENGTH newlines lines)
if(NOT lines EQUAL 1 OR NOT err MATCHES "\n$")
  message(FATAL_ERROR "stderr is not one line (${lines} newlines): ${err}")
endif()
if(NOT err MATCHES "${EXPECT}")
  message(FATAL_ERROR "stderr does not match '${EXPECT}': ${err}")
endif()
