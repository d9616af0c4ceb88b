#include "sim/predator_prey.h"

#include <cmath>
#include <limits>
#include <numbers>

#include "sim/check.h"

namespace rdh::sim {

PredatorPrey::PredatorPrey(const ScenarioParams& params) {
  Require(params.num_agents >= 1, "ScenarioParams.num_agents must be >= 1", params.num_agents);
  Require(params.num_prey >= 1 || params.num_prey == -1,
          "ScenarioParams.num_prey must be >= 1 (or -1: default)", params.num_prey);
  Require(params.num_obstacles >= -1, "ScenarioParams.num_obstacles must be >= 0 (or -1: default)",
          params.num_obstacles);
  num_agents_ = params.num_agents;
  // The paper's table: 3 predators -> 1 prey, 2 obstacles; 6 -> 2, 4; 9 -> 3, 6.
  num_prey_ = params.num_prey > 0 ? params.num_prey : std::max(1, num_agents_ / 3);
  num_obstacles_ = params.num_obstacles >= 0 ? params.num_obstacles : 2 * num_prey_;
  for (int i = 0; i < num_agents_; ++i) {
    entities_.push_back(
        {EntityKind::kAgent, kPredatorRadius, 1.0, true, true, kPredatorMaxSpeed, kPredatorAccel});
  }
  for (int i = 0; i < num_prey_; ++i) {
    // The prey's force is the chosen point itself (accel 1): no acceleration scaling.
    entities_.push_back({EntityKind::kPrey, kPreyRadius, 1.0, true, true, kPreyMaxSpeed, 1.0});
  }
  for (int i = 0; i < num_obstacles_; ++i) {
    entities_.push_back({EntityKind::kObstacle, kObstacleRadius, 1.0, false, true, 0.0, 0.0});
  }
}

void PredatorPrey::Reset(std::span<EntityState> states, Rng& rng) const {
  for (size_t i = 0; i < states.size(); ++i) {
    const double half = entities_[i].kind == EntityKind::kObstacle ? 0.9 : 1.0;
    const double x = rng.Uniform(-half, half);
    const double y = rng.Uniform(-half, half);
    states[i].pos = Vec2(x, y);
    states[i].vel = Vec2::Zero();
  }
}

Vec2 PredatorPrey::PreyForce(const World& world, int prey, Rng& rng) const {
  const Vec2 me = world.state(prey).pos;
  const double capture2 = (kPredatorRadius + kPreyRadius) * (kPredatorRadius + kPreyRadius);
  int closest = 0;
  double closest_dist = std::numeric_limits<double>::infinity();
  for (int p = 0; p < num_agents_; ++p) {
    const double d = (world.state(p).pos - me).squaredNorm();
    if (d < closest_dist) {
      closest_dist = d;
      closest = p;
    }
  }
  const Vec2 chaser = world.state(closest).pos;
  const double chaser_dist = std::sqrt(closest_dist);
  Vec2 best = Vec2::Zero();
  double best_score = -std::numeric_limits<double>::infinity();
  for (int c = 0; c < kPreyCandidates; ++c) {
    const double r = std::sqrt(rng.Uniform());
    const double angle = 2.0 * std::numbers::pi * rng.Uniform();
    // A candidate at radius r scores at most (chaser_dist + r)^2: when that cannot beat the best,
    // skip the trigonometry (both draws are still consumed, so the stream is unchanged).
    const double bound = chaser_dist + r;
    if (bound * bound <= best_score) continue;
    const Vec2 point(r * std::cos(angle), r * std::sin(angle));
    const Vec2 target = me + point;
    bool excluded = false;
    for (int p = 0; p < num_agents_ && !excluded; ++p) {
      excluded = (target - world.state(p).pos).squaredNorm() < capture2;
    }
    if (excluded) continue;
    // Squared distances throughout: the same choice as with distances, without the square roots.
    const double score = (target - chaser).squaredNorm();
    if (score > best_score) {
      best_score = score;
      best = point;
    }
  }
  return best;
}

void PredatorPrey::ScriptedForces(const World& world, Rng& rng, std::span<Vec2> forces) const {
  for (int k = 0; k < num_prey_; ++k) {
    const int prey = num_agents_ + k;
    forces[prey] = PreyForce(world, prey, rng) * entities_[prey].accel;
  }
}

double PredatorPrey::Reward(const World& world) const {
  const double capture = kPredatorRadius + kPreyRadius;
  int contacts = 0;
  for (int p = 0; p < num_agents_; ++p) {
    for (int k = num_agents_; k < num_agents_ + num_prey_; ++k) {
      contacts += (world.state(p).pos - world.state(k).pos).norm() < capture ? 1 : 0;
    }
  }
  return kCaptureReward * contacts;
}

}  // namespace rdh::sim
