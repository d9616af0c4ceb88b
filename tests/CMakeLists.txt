include(GoogleTest)

# One test binary per source folder (each links its folder's library); every TEST is its own ctest.
function(rdh_test_binary name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES} test_main.cc)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} rdh_policy GTest::gtest)
  target_compile_definitions(${name} PRIVATE RDH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

rdh_test_binary(sim_tests
  SOURCES
    sim/env_test.cc
    sim/navigation_test.cc
    sim/predator_prey_test.cc
    sim/rng_test.cc
    sim/scripted_policy_test.cc
    sim/world_test.cc
  LIBS rdh_sim)

rdh_test_binary(nodes_tests
  SOURCES
    nodes/checkpoint_test.cc
    nodes/evaluation_test.cc
    nodes/latent_test.cc
    nodes/policy_input_test.cc
    nodes/report_test.cc
    nodes/run_config_test.cc
    nodes/runtime_test.cc
    nodes/trainer_test.cc
  LIBS rdh_nodes)

rdh_test_binary(policy_tests
  SOURCES
    policy/cem_test.cc
    policy/rdhnet_test.cc
    policy/weights_test.cc
  LIBS rdh_policy rdh_nodes)
rdh_test_binary(learner_tests
  SOURCES
    learner/actor_critic_test.cc
    learner/comix_test.cc
    learner/mixer_test.cc
    learner/replay_buffer_test.cc
  LIBS rdh_learner)

# Test files include <torch/torch.h>: reuse the policy library's precompiled header.
target_precompile_headers(policy_tests REUSE_FROM rdh_policy)
target_precompile_headers(nodes_tests REUSE_FROM rdh_policy)
target_precompile_headers(learner_tests REUSE_FROM rdh_policy)

# The DDS runtime: real processes on loopback, each test in its own network namespace when it can
# (root + unshare), else its own domain id and topic namespace.
add_executable(rdh_fault dds/fault_main.cc)
target_link_libraries(rdh_fault PRIVATE rdh_nodes)
foreach(t train_end_to_end topic_tools faults learning many_processes algorithms late_join
          stalled_reader)
  add_test(NAME Dds.${t}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/dds/${t}.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  # Above the scripts' own limits (train_within), which fail with the logs instead.
  set_tests_properties(Dds.${t} PROPERTIES TIMEOUT 420)
endforeach()

# The launch scripts that are not DDS, and the programs' answers to bad input.
foreach(t reproduce bad_input)
  add_test(NAME Scripts.${t}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/${t}.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(Scripts.${t} PROPERTIES TIMEOUT 300)
endforeach()
