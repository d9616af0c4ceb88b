# The process layer, one library per role; the link lines below are the layering (the top-level
# CMakeLists.txt draws the whole graph).

# base: what every process shares, no dependency but CLI11: input errors and the exit-code
# contract, stop signals and the clock, atomic file writes, mean/std, ROS 2 topic names.
add_library(rdh_base STATIC
  base/crc32.cc
  base/files.cc
  base/input_error.cc
  base/main_guard.cc
  base/process.cc
  base/ros_names.cc
  base/stats.cc
)
target_include_directories(rdh_base PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rdh_base PUBLIC CLI11::CLI11)

# dds: the transport. Participant, QoS profiles, typed readers and writers over the idl/ types,
# topic names, DDS Security. No LibTorch, no YAML.
add_library(rdh_dds STATIC
  dds/dds.cc
  dds/security.cc
)
target_link_libraries(rdh_dds PUBLIC rdh_base rdh_msgs PRIVATE OpenSSL::Crypto)

# run: a training run without DDS. Configuration (YAML), CLI options, run folders, checkpoints,
# the sim <-> policy boundary, the shared TrainingLoop, the in-process trainer, evaluation.
add_library(rdh_run STATIC
  run/agent_factory.cc
  run/checkpoint.cc
  run/cli.cc
  run/episode_journal.cc
  run/evaluation.cc
  run/network_main.cc
  run/policy_input.cc
  run/progress.cc
  run/config_keys.cc
  run/run_config.cc
  run/run_folder.cc
  run/seeds.cc
  run/trainer.cc
  run/training_loop.cc
  run/yaml_section.cc
)
target_link_libraries(rdh_run PUBLIC rdh_base rdh_sim rdh_learner yaml-cpp)
target_precompile_headers(rdh_run REUSE_FROM rdh_policy)

# analysis: what reads finished runs. The report, rendered episodes, latent compactness.
add_library(rdh_analysis STATIC
  analysis/latent.cc
  analysis/render.cc
  analysis/report.cc
  analysis/report_plots.cc
)
target_link_libraries(rdh_analysis PUBLIC rdh_run)
target_precompile_headers(rdh_analysis REUSE_FROM rdh_policy)

# runtime: the three DDS processes over run/ and dds/. Message conversion and validation,
# transition reassembly, the weights stream, status heartbeats.
add_library(rdh_runtime STATIC
  runtime/agent_node.cc
  runtime/episode_assembler.cc
  runtime/learner_node.cc
  runtime/messages.cc
  runtime/sim_node.cc
  runtime/status.cc
  runtime/weights_stream.cc
)
target_link_libraries(rdh_runtime PUBLIC rdh_run rdh_dds)
target_precompile_headers(rdh_runtime REUSE_FROM rdh_policy)

# inspect: what rdh_topic reads and writes: discovery of any vendor's participants and endpoints,
# ROS 2 names, the project's types as text and from YAML, any other type as raw bytes. No LibTorch.
# The ROS 2 interface definitions are compiled in for `rdh_topic interface show`.
file(GLOB rdh_msg_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/idl/rdhnet_msgs/msg/*.msg)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${rdh_msg_files})  # re-read on edit
set(RDH_MSG_ENTRIES "")
foreach(f ${rdh_msg_files})
  get_filename_component(n ${f} NAME_WE)
  file(READ ${f} text)
  string(APPEND RDH_MSG_ENTRIES "      {\"${n}\", R\"rdhmsg(${text})rdhmsg\"},\n")
endforeach()
configure_file(inspect/interfaces_data.cc.in ${CMAKE_CURRENT_BINARY_DIR}/interfaces_data.cc @ONLY)
add_library(rdh_inspect STATIC
  inspect/discovery.cc
  inspect/interfaces.cc
  ${CMAKE_CURRENT_BINARY_DIR}/interfaces_data.cc
  inspect/mcap.cc
  inspect/raw.cc
  inspect/samples.cc
  inspect/scene.cc
  inspect/select.cc
  inspect/subscribe.cc
  inspect/text.cc
  inspect/window.cc
)
target_link_libraries(rdh_inspect PUBLIC rdh_dds yaml-cpp PRIVATE zstd::libzstd_shared ${LZ4_LIBRARY})
target_include_directories(rdh_inspect PRIVATE ${LZ4_INCLUDE_DIR})

# bridge: the Foxglove WebSocket server of `rdh_topic bridge`, and the live page it serves
# (bridge/page.html, compiled in). websocketpp 0.8's headers do not compile as C++20, so its one
# file is built as C++17; its header includes neither websocketpp nor asio.
file(READ bridge/page.html RDH_LIVE_PAGE)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bridge/page.html)
configure_file(bridge/page_data.cc.in ${CMAKE_CURRENT_BINARY_DIR}/page_data.cc @ONLY)
add_library(rdh_bridge STATIC bridge/foxglove_server.cc ${CMAKE_CURRENT_BINARY_DIR}/page_data.cc)
set_source_files_properties(bridge/foxglove_server.cc PROPERTIES COMPILE_OPTIONS "-std=c++17")
target_include_directories(rdh_bridge PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${ASIO_INCLUDE_DIR})
target_link_libraries(rdh_bridge PRIVATE websocketpp::websocketpp nlohmann_json::nlohmann_json)
target_compile_definitions(rdh_bridge PRIVATE ASIO_STANDALONE)

# tools: one thin main per program, all in build/nodes/ where the launch scripts find them.
function(rdh_tool name source)
  add_executable(${name} tools/${source})
  target_link_libraries(${name} PRIVATE ${ARGN})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()
rdh_tool(rdh_train train_main.cc rdh_run)
rdh_tool(rdh_evaluate evaluate_main.cc rdh_analysis)
rdh_tool(rdh_rollout rollout_main.cc rdh_run)
rdh_tool(rdh_report report_main.cc rdh_analysis)
rdh_tool(rdh_render render_main.cc rdh_analysis)
rdh_tool(sim_node sim_node_main.cc rdh_runtime)
rdh_tool(agent_node agent_node_main.cc rdh_runtime)
rdh_tool(learner_node learner_node_main.cc rdh_runtime)
rdh_tool(rdh_topic topic_main.cc rdh_inspect rdh_bridge)
target_sources(rdh_topic PRIVATE  # one file per verb (or family), over inspect/
  tools/topic/bag.cc tools/topic/bridge.cc tools/topic/echo.cc tools/topic/info.cc tools/topic/interface.cc
  tools/topic/list.cc tools/topic/node.cc tools/topic/pub.cc tools/topic/rate.cc
  tools/topic/verb.cc)
rdh_tool(rdh_security security_main.cc rdh_dds)
