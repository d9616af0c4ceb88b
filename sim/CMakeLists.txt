# The particle world and its scenarios: Eigen only (no DDS, no YAML, no torch).
add_library(rdh_sim STATIC
  env.cc
  navigation.cc
  predator_prey.cc
  scenario.cc
  scripted_policy.cc
  world.cc
)
target_include_directories(rdh_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rdh_sim PUBLIC Eigen3::Eigen)
