# The process layer: configuration loading, the sim <-> policy boundary, the in-process trainer
# and the DDS nodes. The only folder that sees YAML and DDS.
add_library(rdh_nodes STATIC
  agent_factory.cc
  agent_node.cc
  checkpoint.cc
  cli.cc
  dds.cc
  dds_security.cc
  episode_assembler.cc
  evaluation.cc
  input_error.cc
  latent.cc
  learner_node.cc
  main_guard.cc
  policy_input.cc
  progress.cc
  render.cc
  report.cc
  run_config.cc
  run_folder.cc
  runtime.cc
  sim_node.cc
  trainer.cc
  yaml_section.cc
)
target_include_directories(rdh_nodes PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rdh_nodes PUBLIC rdh_sim rdh_learner rdh_msgs yaml-cpp CLI11::CLI11
  PRIVATE OpenSSL::Crypto)
target_precompile_headers(rdh_nodes REUSE_FROM rdh_policy)

add_executable(rdh_rollout rollout_main.cc)
target_link_libraries(rdh_rollout PRIVATE rdh_nodes CLI11::CLI11)

add_executable(rdh_evaluate evaluate_main.cc)
target_link_libraries(rdh_evaluate PRIVATE rdh_nodes CLI11::CLI11)

add_executable(rdh_report report_main.cc)
target_link_libraries(rdh_report PRIVATE rdh_nodes CLI11::CLI11)

add_executable(rdh_render render_main.cc)
target_link_libraries(rdh_render PRIVATE rdh_nodes CLI11::CLI11)

add_executable(rdh_train train_main.cc)
target_link_libraries(rdh_train PRIVATE rdh_nodes CLI11::CLI11)

# The DDS runtime: one process per role, and the topic tool.
foreach(node sim_node agent_node learner_node)
  add_executable(${node} ${node}_main.cc)
  target_link_libraries(${node} PRIVATE rdh_nodes)
endforeach()
add_executable(rdh_topic topic_main.cc)
target_link_libraries(rdh_topic PRIVATE rdh_nodes)
add_executable(rdh_security security_main.cc)
target_link_libraries(rdh_security PRIVATE rdh_nodes)
