<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>airground_msgs</name>
  <version>0.1.0</version>
  <description>
    The mission messages of airground (cooperative air-ground target search): targets found
    by the UAV, the allocator's assignments, task ends, the mission phase, the quadrotor's
    actuator inputs and the nodes' status. The robots' sensors and commands use ROS 2's
    standard messages (sensor_msgs/LaserScan, sensor_msgs/Image, nav_msgs/Odometry,
    geometry_msgs/Twist, rosgraph_msgs/Clock).
  </description>
  <maintainer email="airground@example.org">airground</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>ament_cmake</buildtool_depend>
  <buildtool_depend>rosidl_default_generators</buildtool_depend>

  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>

  <exec_depend>rosidl_default_runtime</exec_depend>
  <member_of_group>rosidl_interface_packages</member_of_group>

  <export>
    <build_type>ament_cmake</build_type>
  </export>
</package>
