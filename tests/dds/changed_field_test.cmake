# cmake -DPYTHON=python3 -DSCRIPT=rosidl_dds_idl.py -DMSG_ROOTS="a;b" -DIDL_DIR=msgs/idl
#       -DWORK_DIR=dir -P changed_field_test.cmake
# Copies IDL_DIR into WORK_DIR with one field type changed (geometry_msgs/Vector3's y: double
# → float) and checks that the comparison fails (exit code 1) and names that field.
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
file(GLOB idl_files ${IDL_DIR}/*.idl)
file(COPY ${idl_files} DESTINATION ${WORK_DIR})

file(READ ${WORK_DIR}/geometry_msgs.idl text)
# [^}]* keeps the match inside struct Vector3_.
string(REGEX REPLACE "(struct Vector3_[^}]*)double([ \t\r\n]+y_[ \t\r\n]*;)" "\\1float\\2" changed "${text}")
if(changed STREQUAL text)
  message(FATAL_ERROR "${IDL_DIR}/geometry_msgs.idl has no 'double y_;' in struct Vector3_ to change")
endif()
file(WRITE ${WORK_DIR}/geometry_msgs.idl "${changed}")

set(CMD ${PYTHON} ${SCRIPT} --compare ${MSG_ROOTS} --idl-dir ${WORK_DIR})
set(EXPECT_RC 1)
set(EXPECT_STDERR "(^|\n)geometry_msgs/Vector3: field 2: expected 'double y_' got 'float y_'\n")
include(${CMAKE_CURRENT_LIST_DIR}/expect_run.cmake)
