# cmake -DCMD="prog;arg;..." -DFIELDS="a;b" -P expect_one_json.cmake
# Passes when the command exits 0 and its stdout is one line holding one JSON object that has
# every field of FIELDS: what a --json option promises to a script that parses stdout whole.
execute_process(COMMAND ${CMD} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "exit code '${rc}'; stderr: ${err}")
endif()
string(REGEX MATCHALL "\n" newlines "${out}")
list(LENGTH newlines lines)
if(NOT lines EQUAL 1 OR NOT out MATCHES "^{.*}\n$")
  message(FATAL_ERROR "stdout is not one JSON line (${lines} lines): ${out}")
endif()
foreach(field IN LISTS FIELDS)
  string(JSON type ERROR_VARIABLE missing TYPE "${out}" ${field})
  if(missing)
    message(FATAL_ERROR "no field '${field}' in: ${out}")
  endif()
endforeach()
