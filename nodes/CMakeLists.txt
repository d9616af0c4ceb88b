# The process layer: configuration loading and (later) the DDS nodes. The only folder that sees
# YAML and DDS.
add_library(rdh_nodes STATIC
  run_config.cc
  yaml_section.cc
)
target_include_directories(rdh_nodes PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rdh_nodes PUBLIC rdh_sim yaml-cpp)

add_executable(rdh_rollout rollout_main.cc)
target_link_libraries(rdh_rollout PRIVATE rdh_nodes CLI11::CLI11)
