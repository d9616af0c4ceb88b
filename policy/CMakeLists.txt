# RDHNet, the baseline networks and CEM: LibTorch + Eigen, no sim headers.
add_library(rdh_policy STATIC
  agent_policy.cc
  allocator.cc
  cem.cc
  fused_cem.cc
  fused_kernels.cc
  fused_mlp.cc
  fused_rdhnet.cc
  hpn.cc
  hypernet.cc
  mlp.cc
  obs_batch.cc
  rdhnet.cc
  weights.cc
)
target_include_directories(rdh_policy PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rdh_policy PUBLIC ${TORCH_LIBRARIES} Eigen3::Eigen OpenMP::OpenMP_CXX)
# <torch/torch.h> costs ~20 s per file to parse: parse it once for the whole library.
target_precompile_headers(rdh_policy PRIVATE <torch/torch.h>)
# The fused path's loops include no LibTorch header (and are built once per x86-64 ISA level);
# -ffp-contract=fast lets a multiply and an add become one FMA (ISO C++ mode forbids it by
# default), twice the arithmetic per cycle.
set_source_files_properties(fused_kernels.cc PROPERTIES SKIP_PRECOMPILE_HEADERS ON
                            COMPILE_OPTIONS -ffp-contract=fast)
