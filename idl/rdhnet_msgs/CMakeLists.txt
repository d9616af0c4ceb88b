# A ROS 2 interface package (not part of the rdhnet build): copy or link it into a colcon
# workspace, `colcon build --packages-select rdhnet_msgs`, source the install, and
# `ros2 topic echo /agent_0/observation` shows the runtime's samples.
cmake_minimum_required(VERSION 3.8)
project(rdhnet_msgs)
find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
rosidl_generate_interfaces(${PROJECT_NAME}
  msg/Entity.msg
  msg/WorldState.msg
  msg/ObservedEntity.msg
  msg/Observation.msg
  msg/Action.msg
  msg/Transition.msg
  msg/PolicyWeights.msg
  msg/NodeStatus.msg
  msg/EpisodeSummary.msg
  msg/Evaluation.msg
)
ament_package()
