# RDHNet, the baseline networks and CEM: LibTorch + Eigen, no sim headers.
add_library(rdh_policy STATIC
  agent_policy.cc
  allocator.cc
  cem.cc
  hpn.cc
  hypernet.cc
  mlp.cc
  obs_batch.cc
  rdhnet.cc
  weights.cc
)
target_include_directories(rdh_policy PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rdh_policy PUBLIC ${TORCH_LIBRARIES} Eigen3::Eigen)
# <torch/torch.h> costs ~20 s per file to parse: parse it once for the whole library.
target_precompile_headers(rdh_policy PRIVATE <torch/torch.h>)
