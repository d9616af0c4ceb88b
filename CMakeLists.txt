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
find_package(CycloneDDS REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
# libcrypto: the DDS Security enclave checks (nodes/dds_security.cc) read the certificates Cyclone's
# security plugins, themselves built on OpenSSL, will read, to name a bad file before they refuse it.
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
if(RDH_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
endif()
if(RDH_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

# The link graph is the architecture:
#   rdh_sim     -> Eigen                      (particle world, scenarios)
#   rdh_policy  -> LibTorch, Eigen            (RDHNet, baselines, CEM; no sim headers)
#   rdh_learner -> rdh_policy                 (replay, mixers, algorithms)
#   rdh_msgs    -> CycloneDDS                 (the generated message types of idl/)
#   rdh_nodes   -> rdh_sim, rdh_learner, rdh_msgs, yaml-cpp   (the only DDS/YAML user)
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
