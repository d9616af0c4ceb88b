<?xml version="1.0"?>
<package format="3">
  <name>rdh_rclcpp_agent</name>
  <version>0.1.0</version>
  <description>A plain rclcpp node that takes one rdhnet agent's place (the ROS 2 tests).</description>
  <maintainer email="rdhnet@users.noreply.github.com">rdhnet</maintainer>
  <license>see the rdhnet repository</license>
  <buildtool_depend>ament_cmake</buildtool_depend>
  <depend>rclcpp</depend>
  <depend>rdhnet_msgs</depend>
  <export>
    <build_type>ament_cmake</build_type>
  </export>
</package>
