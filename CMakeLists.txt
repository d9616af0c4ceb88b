cmake_minimum_required(VERSION 3.22)
# C is enabled for the code idlc generates from idl/.
project(rdhnet VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# -ffp-contract=off: no fused multiply-add, so trajectories (and the golden hash test) are the same
# whatever the compiler decides to contract.
add_compile_options(-Wall -Wextra -ffp-contract=off)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(RDH_BUILD_TESTS "Build the test suite" ON)
option(RDH_BUILD_BENCH "Build the benchmarks" ON)

# Every dependency is found once, here. All come from Debian packages.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Torch REQUIRED)
# LibTorch's at::parallel_for is a header template: the code that calls it (the learner's target
# CEM blocks) must itself be compiled with OpenMP, or it runs every block on the calling thread.
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(CycloneDDS REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
# libcrypto: the DDS Security enclave checks (nodes/dds/security.cc) read the certificates Cyclone's
# security plugins, themselves built on OpenSSL, will read, to name a bad file before they refuse it.
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
# zstd and lz4 (libzstd-dev, liblz4-dev): the compressed chunks of rdh_topic bag record's MCAP
# files, the two compressions the format names. liblz4-dev ships no CMake package.
find_package(zstd REQUIRED CONFIG)
find_path(LZ4_INCLUDE_DIR lz4frame.h REQUIRED)
find_library(LZ4_LIBRARY lz4 REQUIRED)
# rdh_topic bridge: the Foxglove WebSocket server (websocketpp over standalone asio, both
# header-only) and the protocol's JSON.
find_package(websocketpp REQUIRED CONFIG)
find_path(ASIO_INCLUDE_DIR asio.hpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED CONFIG)
if(RDH_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
endif()
if(RDH_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

# The link graph is the architecture (each library links only what is drawn below it):
#
#   tools (nodes/tools/, one thin main per program, all in build/nodes/)
#     rdh_train rdh_rollout ---------------------------------> rdh_run
#     rdh_evaluate rdh_report rdh_render ----> rdh_analysis -> rdh_run
#     sim_node agent_node learner_node ------> rdh_runtime --> rdh_run, rdh_dds
#     rdh_topic ---------------------------> rdh_inspect ----> rdh_dds, yaml-cpp
#     rdh_security ------------------------------------------> rdh_dds
#
#   rdh_runtime  nodes/runtime/   the three DDS processes: conversion, reassembly, weights stream
#   rdh_analysis nodes/analysis/  report, rendered episodes, latent compactness
#   rdh_inspect  nodes/inspect/   discovery, ROS 2 names, the project's types as text and YAML
#   rdh_run      nodes/run/       config (YAML), run folders, checkpoints, TrainingLoop, trainer,
#                                 evaluation -> rdh_sim, rdh_learner, rdh_base, yaml-cpp   (no DDS)
#   rdh_dds      nodes/dds/       participant, QoS, typed readers/writers, topics, security
#                                 -> rdh_msgs, rdh_base, libcrypto          (no LibTorch, no YAML)
#   rdh_base     nodes/base/      errors and exit codes, signals, clock, files, stats -> CLI11
#   rdh_learner  learner/         replay, mixers, COMIX, actor-critics -> rdh_policy
#   rdh_policy   policy/          RDHNet, baselines, CEM -> LibTorch, Eigen     (no sim headers)
#   rdh_sim      sim/             particle world, scenarios -> Eigen
#   rdh_msgs     idl/             the generated message types -> CycloneDDS
add_subdirectory(idl)
add_subdirectory(sim)
add_subdirectory(policy)
add_subdirectory(learner)
add_subdirectory(nodes)

if(RDH_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(RDH_BUILD_BENCH)
  add_subdirectory(bench)
endif()
