# The process layer: configuration loading, the sim <-> policy boundary and (later) the DDS nodes.
# The only folder that sees YAML and DDS.
add_library(rdh_nodes STATIC
  policy_input.cc
  run_config.cc
  yaml_section.cc
)
target_include_directories(rdh_nodes PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rdh_nodes PUBLIC rdh_sim rdh_policy yaml-cpp)

add_executable(rdh_rollout rollout_main.cc)
target_link_libraries(rdh_rollout PRIVATE rdh_nodes CLI11::CLI11)
