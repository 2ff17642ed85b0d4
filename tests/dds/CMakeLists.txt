# ROS 2 wire compatibility, checked from ROS 2's own message definitions (ros2_msgs/, see
# its README) and never from airground's IDL (msgs/idl), which is what is being checked:
# - MessageDefinitions.*: rosidl_dds_idl.py makes the DDS IDL rosidl would make from
#   ros2_msgs/ and msgs/airground_msgs/msg and compares msgs/idl with it, struct by struct;
# - airground_ros2_listener: a ROS 2-side subscriber whose types idlc generates from that
#   IDL, for a test that runs it beside `airground mission --processes`.
find_package(Python3 REQUIRED COMPONENTS Interpreter)

set(ROSIDL_DDS_IDL ${CMAKE_CURRENT_SOURCE_DIR}/rosidl_dds_idl.py)
set(ROS2_MSGS_DIR ${CMAKE_CURRENT_SOURCE_DIR}/ros2_msgs)
# The vendored packages; rosidl_dds_idl.py writes <pkg>.idl for each.
set(ROS2_PACKAGES builtin_interfaces std_msgs geometry_msgs nav_msgs sensor_msgs rosgraph_msgs)
set(ROS2_MSG_FILES
  builtin_interfaces/msg/Time.msg
  std_msgs/msg/Header.msg
  geometry_msgs/msg/Point.msg
  geometry_msgs/msg/Pose.msg
  geometry_msgs/msg/PoseStamped.msg
  geometry_msgs/msg/PoseWithCovariance.msg
  geometry_msgs/msg/Quaternion.msg
  geometry_msgs/msg/Twist.msg
  geometry_msgs/msg/TwistWithCovariance.msg
  geometry_msgs/msg/Vector3.msg
  nav_msgs/msg/Odometry.msg
  rosgraph_msgs/msg/Clock.msg
  sensor_msgs/msg/Image.msg
  sensor_msgs/msg/LaserScan.msg)
list(TRANSFORM ROS2_MSG_FILES PREPEND ${ROS2_MSGS_DIR}/)

# ---------------------------------------------------------------------------------------
# msgs/idl against the .msg files.

add_test(NAME MessageDefinitions.ProjectIdlIsWhatRosidlMakesFromTheMsgFiles
         COMMAND ${Python3_EXECUTABLE} ${ROSIDL_DDS_IDL}
                 --compare ${ROS2_MSGS_DIR} ${PROJECT_SOURCE_DIR}/msgs
                 --idl-dir ${PROJECT_SOURCE_DIR}/msgs/idl)

# The comparison notices a change: a copy of msgs/idl with Vector3's y a float.
add_test(NAME MessageDefinitions.ComparisonFindsAChangedField
         COMMAND ${CMAKE_COMMAND} -DPYTHON=${Python3_EXECUTABLE} -DSCRIPT=${ROSIDL_DDS_IDL}
                 "-DMSG_ROOTS=${ROS2_MSGS_DIR};${PROJECT_SOURCE_DIR}/msgs"
                 -DIDL_DIR=${PROJECT_SOURCE_DIR}/msgs/idl -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/changed_field
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/changed_field_test.cmake)

# Bad .msg input: exit code 2 and one line naming file:line (the project's rule).
foreach(bad_case IN ITEMS MalformedLine UnknownType)
  add_test(NAME MessageDefinitions.BadMsgIsOneLineNamingFileAndLine.${bad_case}
           COMMAND ${CMAKE_COMMAND} -DPYTHON=${Python3_EXECUTABLE} -DSCRIPT=${ROSIDL_DDS_IDL}
                   -DCASE=${bad_case} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/bad_msg_${bad_case}
                   -DEXPECT_ERROR=${AIRGROUND_EXPECT_ERROR}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/bad_msg_test.cmake)
endforeach()

# ---------------------------------------------------------------------------------------
# The listener, from ROS 2's definitions only: .msg → DDS IDL (rosidl_dds_idl.py) → C (idlc,
# as ROS 2's RMWs put the types on the wire: final extensibility, no type information,
# case-sensitive names).

set(ROS2_IDL_DIR ${CMAKE_CURRENT_BINARY_DIR}/ros2_idl)
set(ROS2_IDL_FILES ${ROS2_PACKAGES})
list(TRANSFORM ROS2_IDL_FILES PREPEND ${ROS2_IDL_DIR}/)
list(TRANSFORM ROS2_IDL_FILES APPEND .idl)
add_custom_command(
  OUTPUT ${ROS2_IDL_FILES}
  COMMAND ${Python3_EXECUTABLE} ${ROSIDL_DDS_IDL} --generate ${ROS2_MSGS_DIR} --out ${ROS2_IDL_DIR}
  DEPENDS ${ROSIDL_DDS_IDL} ${ROS2_MSG_FILES}
  COMMENT "DDS IDL of ROS 2's messages (tests/dds/ros2_msgs)"
  VERBATIM)
# idlc writes <pkg>.c and <pkg>.h into this folder; its commands depend on the IDL above.
idlc_generate(TARGET airground_ros2_types FILES ${ROS2_IDL_FILES}
  FEATURES case-sensitive DEFAULT_EXTENSIBILITY final NO_TYPE_INFO)

add_executable(airground_ros2_listener ros2_listener.cpp)
target_link_libraries(airground_ros2_listener PRIVATE airground_ros2_types CycloneDDS::ddsc)
target_compile_options(airground_ros2_listener PRIVATE -Wall -Wextra -Wpedantic)

# With nothing published it fails and says so: every count 0, exit code 1.
add_test(NAME Ros2Listener.FailsWhenNothingIsPublished
         COMMAND ${CMAKE_COMMAND}
                 "-DCMD=$<TARGET_FILE:airground_ros2_listener>;--domain;211;--seconds;2;--robot;ugv0"
                 -DEXPECT_RC=1 "-DEXPECT_STDOUT=^[{].clock.: 0, .scan.: 0, .cmd_vel.: 0, .last_clock_s.: null, .scan_rays.: 0, .errors.: \\[\\][}]\n$"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_run.cmake)
set_tests_properties(Ros2Listener.FailsWhenNothingIsPublished PROPERTIES TIMEOUT 30)
