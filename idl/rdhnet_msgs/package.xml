<?xml version="1.0"?>
<package format="3">
  <name>rdhnet_msgs</name>
  <version>0.1.0</version>
  <description>Message types of the rdhnet runtime, for echoing its topics from ROS 2.</description>
  <maintainer email="rdhnet@users.noreply.github.com">rdhnet</maintainer>
  <license>see the rdhnet repository</license>
  <buildtool_depend>ament_cmake</buildtool_depend>
  <buildtool_depend>rosidl_default_generators</buildtool_depend>
  <exec_depend>rosidl_default_runtime</exec_depend>
  <member_of_group>rosidl_interface_packages</member_of_group>
  <export>
    <build_type>ament_cmake</build_type>
  </export>
</package>
