#include "sim/scripted_policy.h"

#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace rdh::sim {
namespace {

constexpr double kGainP = 4.0;  // action per metre of error
constexpr double kGainD = 1.5;  // action per m/s of own velocity

Vec2 Clamp(const Vec2& a) { return a.cwiseMax(-1.0).cwiseMin(1.0); }

Vec2 Navigate(const Observation& obs) {
  std::vector<Vec2> agents{Vec2::Zero()};  // self first, at the origin
  std::vector<Vec2> landmarks;
  for (const auto& e : obs.others) {
    if (e.kind == EntityKind::kAgent) agents.push_back(e.pos);
    if (e.kind == EntityKind::kLandmark) landmarks.push_back(e.pos);
  }
  if (landmarks.empty()) return Vec2::Zero();
  std::vector<bool> agent_used(agents.size(), false), landmark_used(landmarks.size(), false);
  for (size_t round = 0; round < std::min(agents.size(), landmarks.size()); ++round) {
    double best = std::numeric_limits<double>::infinity();
    size_t best_a = 0, best_l = 0;
    for (size_t a = 0; a < agents.size(); ++a) {
      if (agent_used[a]) continue;
      for (size_t l = 0; l < landmarks.size(); ++l) {
        if (landmark_used[l]) continue;
        const double d = (agents[a] - landmarks[l]).squaredNorm();
        if (d < best) {
          best = d;
          best_a = a;
          best_l = l;
        }
      }
    }
    if (best_a == 0) return Clamp(kGainP * landmarks[best_l] - kGainD * obs.own_vel);
    agent_used[best_a] = true;
    landmark_used[best_l] = true;
  }
  return Vec2::Zero();  // more agents than landmarks and none left for this one
}

Vec2 Chase(const Observation& obs) {
  const ObservedEntity* target = nullptr;
  for (const auto& e : obs.others) {
    if (e.kind == EntityKind::kPrey && (!target || e.pos.norm() < target->pos.norm())) target = &e;
  }
  if (!target) return Vec2::Zero();
  const Vec2 lead = target->pos + 0.2 * target->vel;  // aim a little ahead of the prey
  const double d = lead.norm();
  return d > 1e-9 ? Vec2(lead / d) : Vec2::Zero();
}

}  // namespace

Vec2 ScriptedAction(std::string_view scenario, const Observation& obs) {
  if (scenario == "navigation") return Navigate(obs);
  if (scenario == "predator_prey") return Chase(obs);
  throw std::invalid_argument("ScriptedAction has no policy for scenario '" +
                              std::string(scenario) + "'");
}

Vec2 RandomAction(Rng& rng) { return Vec2(rng.Uniform(-1.0, 1.0), rng.Uniform(-1.0, 1.0)); }

}  // namespace rdh::sim
