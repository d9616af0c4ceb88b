#include "sim/navigation.h"

#include <limits>

#include "sim/check.h"

namespace rdh::sim {

Navigation::Navigation(const ScenarioParams& params) : reward_(params.reward) {
  Require(params.num_agents >= 1, "ScenarioParams.num_agents must be >= 1", params.num_agents);
  Require(params.num_obstacles >= -1, "ScenarioParams.num_obstacles must be >= 0 (or -1: default)",
          params.num_obstacles);
  num_agents_ = params.num_agents;
  num_obstacles_ = params.num_obstacles < 0 ? 0 : params.num_obstacles;
  for (int i = 0; i < num_agents_; ++i) {
    entities_.push_back({EntityKind::kAgent, kAgentRadius, 1.0, true, true, 0.0, kAgentAccel});
  }
  for (int i = 0; i < num_agents_; ++i) {
    entities_.push_back({EntityKind::kLandmark, kLandmarkRadius, 1.0, false, false, 0.0, 0.0});
  }
  for (int i = 0; i < num_obstacles_; ++i) {
    entities_.push_back({EntityKind::kObstacle, kObstacleRadius, 1.0, false, true, 0.0, 0.0});
  }
}

void Navigation::Reset(std::span<EntityState> states, Rng& rng) const {
  for (size_t i = 0; i < states.size(); ++i) {
    const double half = entities_[i].kind == EntityKind::kObstacle ? 0.9 : 1.0;
    const double x = rng.Uniform(-half, half);
    const double y = rng.Uniform(-half, half);
    states[i].pos = Vec2(x, y);
    states[i].vel = Vec2::Zero();
  }
}

double Navigation::Reward(const World& world) const {
  const int n = num_agents_;
  double reward = 0.0;
  // Coverage: every landmark is charged the distance to its nearest agent.
  for (int l = n; l < 2 * n; ++l) {
    double nearest = std::numeric_limits<double>::infinity();
    for (int a = 0; a < n; ++a) {
      nearest = std::min(nearest, (world.state(a).pos - world.state(l).pos).norm());
    }
    reward -= nearest;
  }
  auto touching = [&world](int a, int b) {
    return (world.state(a).pos - world.state(b).pos).norm() <
           world.def(a).radius + world.def(b).radius;
  };
  if (reward_ == NavigationReward::kAuthors) {
    // As the authors' code: agent 0's collision term, over every agent including itself.
    for (int a = 0; a < n; ++a) reward -= touching(a, 0) ? 1.0 : 0.0;
  } else {
    for (int a = 0; a < n; ++a) {
      for (int b = a + 1; b < n; ++b) reward -= touching(a, b) ? 1.0 : 0.0;
      for (int o = 2 * n; o < world.size(); ++o) reward -= touching(a, o) ? 1.0 : 0.0;
    }
  }
  return reward;
}

}  // namespace rdh::sim
