# cmake -DPYTHON=python3 -DSCRIPT=rosidl_dds_idl.py -DCASE=MalformedLine|UnknownType
#       -DWORK_DIR=dir -DEXPECT_ERROR=tests/support/expect_error.cmake -P bad_msg_test.cmake
# Writes a package with one bad .msg into WORK_DIR and checks that the comparison rejects it
# as bad input: exit code 2, one line on stderr naming the file and the bad line (line 3).
file(REMOVE_RECURSE ${WORK_DIR})
set(msg_file ${WORK_DIR}/bad_msgs/msg/Bad.msg)
if(CASE STREQUAL "MalformedLine")
  # A type without a field name.
  file(WRITE ${msg_file} "# A message with a malformed line.\nfloat64 x\nfloat64\n")
  set(EXPECT "'float64' is not a field")
elseif(CASE STREQUAL "UnknownType")
  file(WRITE ${msg_file} "# A message with a type no package given has.\nfloat64 x\ngeometry_msgs/Nowhere n\n")
  set(EXPECT "unknown type 'geometry_msgs/Nowhere'")
else()
  message(FATAL_ERROR "unknown CASE '${CASE}'")
endif()
file(MAKE_DIRECTORY ${WORK_DIR}/idl)

set(CMD ${PYTHON} ${SCRIPT} --compare ${WORK_DIR} --idl-dir ${WORK_DIR}/idl)
set(EXPECT_RC 2)
set(EXPECT "^${msg_file}:3: ${EXPECT}")
set(ONE_LINE ON)
include(${EXPECT_ERROR})
