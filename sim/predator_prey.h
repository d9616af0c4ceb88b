#pragma once
// Predator-prey (MPE simple_tag as the RDHNet authors ran it): N learning predators, M scripted
// prey that flee, K obstacles; the team scores 10 per predator-prey contact per step.
#include "sim/scenario.h"

namespace rdh::sim {

class PredatorPrey final : public Scenario {
 public:
  static constexpr double kPredatorRadius = 0.075;  // [m]
  static constexpr double kPredatorMaxSpeed = 1.0;  // [m/s]
  static constexpr double kPredatorAccel = 3.0;     // [N] per unit action
  static constexpr double kPreyRadius = 0.05;       // [m]
  static constexpr double kPreyMaxSpeed = 1.3;      // [m/s]
  static constexpr double kObstacleRadius = 0.2;    // [m]
  static constexpr double kCaptureReward = 10.0;    // per (predator, prey) pair in contact
  static constexpr int kPreyCandidates = 100;       // points the prey heuristic draws per step

  explicit PredatorPrey(const ScenarioParams& params);

  std::string_view name() const override { return "predator_prey"; }
  void Reset(std::span<EntityState> states, Rng& rng) const override;
  void ScriptedForces(const World& world, Rng& rng, std::span<Vec2> forces) const override;
  double Reward(const World& world) const override;

  // The prey heuristic for prey entity `prey`: of kPreyCandidates random points p in the unit disk,
  // the one whose target (prey position + p) is farthest from the predator closest to the prey,
  // excluding targets within capture distance of any predator. Returns that point as the force
  // (|F| <= 1), or zero when every candidate is excluded.
  Vec2 PreyForce(const World& world, int prey, Rng& rng) const;

  int num_prey() const { return num_prey_; }
  int num_obstacles() const { return num_obstacles_; }

 private:
  int num_prey_;
  int num_obstacles_;
};

}  // namespace rdh::sim
