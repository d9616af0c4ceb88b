# The runtime's message types. dds/*.idl is what ROS 2's rosidl would generate from
# rdhnet_msgs/msg/*.msg (module rdhnet_msgs::msg::dds_, types Name_), so the DDS type names are
# ROS 2's; rdhnet_msgs/ is that ROS 2 interface package, for ROS 2 users (not built here).
set(RDH_IDL_FILES
  dds/Entity.idl
  dds/WorldState.idl
  dds/ObservedEntity.idl
  dds/Observation.idl
  dds/Action.idl
  dds/Transition.idl
  dds/PolicyWeights.idl
  dds/NodeStatus.idl
  dds/EpisodeSummary.idl
  dds/Evaluation.idl
  dds/ParticipantEntitiesInfo.idl  # ROS 2's graph message (rmw_dds_common), not ours
)
idlc_generate(TARGET rdh_idl_gen FILES ${RDH_IDL_FILES} INCLUDES ${CMAKE_CURRENT_SOURCE_DIR}/dds)
# One static library so the generated C is compiled once.
add_library(rdh_msgs STATIC)
# PRIVATE: the generated sources are compiled here only; consumers get the headers.
target_link_libraries(rdh_msgs PRIVATE rdh_idl_gen PUBLIC CycloneDDS::ddsc)
target_include_directories(rdh_msgs PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
set_target_properties(rdh_msgs PROPERTIES LINKER_LANGUAGE C)

# The ROS 2 type hash of every wire type (idl/type_hashes.cmake), for the endpoints' USER_DATA.
include(${CMAKE_CURRENT_SOURCE_DIR}/type_hashes.cmake)
rdh_type_hashes(
  OUT ${CMAKE_CURRENT_BINARY_DIR}/type_hashes.h
  PACKAGE rdhnet_msgs
  MSG_DIR ${CMAKE_CURRENT_SOURCE_DIR}/rdhnet_msgs/msg
  # rmw_dds_common's graph message, as dds/ParticipantEntitiesInfo.idl has it (Jazzy's layout).
  EXTRA "rmw_dds_common/msg/Gid|char[16] data"
        "rmw_dds_common/msg/NodeEntitiesInfo|string<=256 node_namespace|string<=256 node_name|Gid[] reader_gid_seq|Gid[] writer_gid_seq"
        "rmw_dds_common/msg/ParticipantEntitiesInfo|Gid gid|NodeEntitiesInfo[] node_entities_info_seq")
