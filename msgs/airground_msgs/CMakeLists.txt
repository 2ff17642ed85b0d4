# The ROS 2 interface package of airground's mission messages. Built by colcon on a ROS 2
# machine (`colcon build --packages-select airground_msgs`), not by airground's own build,
# which compiles the same types from ../idl with Cyclone DDS's idlc.
cmake_minimum_required(VERSION 3.8)
project(airground_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(std_msgs REQUIRED)
find_package(geometry_msgs REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/ActuatorCommand.msg"
  "msg/Assignment.msg"
  "msg/MissionPhase.msg"
  "msg/NodeStatus.msg"
  "msg/ReachedEvent.msg"
  "msg/Target.msg"
  "msg/TargetList.msg"
  "msg/TargetObservation.msg"
  DEPENDENCIES std_msgs geometry_msgs
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
