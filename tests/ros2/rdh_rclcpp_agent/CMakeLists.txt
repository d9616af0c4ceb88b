# A ROS 2 package built by tests/ros2/build_ros2.sh over the ROS 2 core and rdhnet_msgs: no
# rdhnet code, only rclcpp and the rosidl-generated message types.
cmake_minimum_required(VERSION 3.8)
project(rdh_rclcpp_agent CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(ament_cmake REQUIRED)
find_package(rclcpp REQUIRED)
find_package(rdhnet_msgs REQUIRED)
add_executable(rclcpp_agent rclcpp_agent.cpp)
target_compile_options(rclcpp_agent PRIVATE -Wall -Wextra)
target_link_libraries(rclcpp_agent rclcpp::rclcpp ${rdhnet_msgs_TARGETS})
install(TARGETS rclcpp_agent DESTINATION lib/${PROJECT_NAME})
ament_package()
