# Replay, mixers and the training algorithms: links the policy library only.
add_library(rdh_learner STATIC
  algorithm.cc
  actor_critic.cc
  comix.cc
  mixer.cc
  replay_buffer.cc
)
target_include_directories(rdh_learner PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rdh_learner PUBLIC rdh_policy)
target_precompile_headers(rdh_learner REUSE_FROM rdh_policy)
