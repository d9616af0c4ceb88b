#pragma once
// Cooperative navigation (MPE simple_spread as the RDHNet authors ran it): N agents cover N
// targets.
#include "sim/scenario.h"

namespace rdh::sim {

class Navigation final : public Scenario {
 public:
  static constexpr double kAgentRadius = 0.15;     // [m]
  static constexpr double kAgentAccel = 5.0;       // [N] per unit action
  static constexpr double kLandmarkRadius = 0.05;  // [m], landmarks do not collide
  static constexpr double kObstacleRadius = 0.2;   // [m]

  explicit Navigation(const ScenarioParams& params);

  std::string_view name() const override { return "navigation"; }
  void Reset(std::span<EntityState> states, Rng& rng) const override;
  double Reward(const World& world) const override;

  NavigationReward reward_mode() const { return reward_; }

 private:
  NavigationReward reward_;
  int num_obstacles_;
};

}  // namespace rdh::sim
