#pragma once
// Random worlds from both task families for the policy tests, and their rotated, translated and
// permuted copies.
#include <cmath>
#include <string>
#include <vector>

#include "nodes/run/policy_input.h"
#include "sim/env.h"
#include "sim/scripted_policy.h"

namespace rdh::testing {

inline sim::EnvConfig TaskConfig(const std::string& scenario, int agents, uint64_t seed) {
  sim::EnvConfig c;
  c.scenario = scenario;
  c.params.num_agents = agents;
  c.seed = seed;
  return c;
}

// A world a few random steps into an episode (so velocities are not zero).
inline sim::Env RandomWorld(const std::string& scenario, int agents, uint64_t seed) {
  sim::Env env(TaskConfig(scenario, agents, seed));
  sim::Rng rng(seed * 7 + 1);
  std::vector<sim::Vec2> actions(env.num_agents());
  const int steps = 1 + static_cast<int>(rng.Below(8));
  for (int s = 0; s < steps; ++s) {
    for (auto& a : actions) a = sim::RandomAction(rng);
    env.Step(actions);
  }
  return env;
}

inline sim::Vec2 Rotate(const sim::Vec2& v, double a) {
  return sim::Vec2(std::cos(a) * v.x() - std::sin(a) * v.y(),
                   std::sin(a) * v.x() + std::cos(a) * v.y());
}

// The same world rotated by `angle` about the origin and shifted by `shift`.
inline sim::Env Transformed(const sim::Env& env, double angle, const sim::Vec2& shift) {
  sim::Env out(env.config());
  for (int i = 0; i < env.num_entities(); ++i) {
    out.mutable_world().state(i).pos = Rotate(env.world().state(i).pos, angle) + shift;
    out.mutable_world().state(i).vel = Rotate(env.world().state(i).vel, angle);
  }
  return out;
}

// Every agent's observation of `env` as one batch (row i = agent i), built straight from the
// simulator's doubles in `dtype` (so double-precision tests see no float rounding).
inline policy::ObsBatch AllAgents(const sim::Env& env, torch::Dtype dtype = torch::kFloat32) {
  const int n = env.num_agents(), e = env.num_entities() - 1;
  const auto opts = torch::TensorOptions().dtype(torch::kFloat64);
  torch::Tensor pos = torch::zeros({n, e, 2}, opts), vel = torch::zeros({n, e, 2}, opts);
  torch::Tensor own_vel = torch::zeros({n, 2}, opts), own_pos = torch::zeros({n, 2}, opts);
  torch::Tensor flat = torch::zeros({n, env.flat_obs_dim()}, opts);
  std::vector<float> f(env.flat_obs_dim());
  for (int i = 0; i < n; ++i) {
    const sim::Observation obs = env.Observe(i);
    for (int j = 0; j < e; ++j) {
      for (int d = 0; d < 2; ++d) {
        pos[i][j][d] = obs.others[j].pos[d];
        vel[i][j][d] = obs.others[j].vel[d];
      }
    }
    for (int d = 0; d < 2; ++d) {
      own_vel[i][d] = obs.own_vel[d];
      own_pos[i][d] = obs.own_pos[d];
    }
    env.FlatObservation(i, f);
    for (int k = 0; k < env.flat_obs_dim(); ++k) flat[i][k] = f[k];
  }
  policy::ObsBatch b;
  b.entity_pos = pos;
  b.entity_vel = vel;
  b.own_vel = own_vel;
  b.own_pos = own_pos;
  b.flat = flat;
  b.agent_id = torch::arange(n);
  return b.To(dtype);
}

struct Task {
  std::string name, scenario;
  int agents;
};
inline std::vector<Task> Tasks() {
  return {{"cn3", "navigation", 3},
          {"cn5", "navigation", 5},
          {"pp3", "predator_prey", 3},
          {"pp6", "predator_prey", 6}};
}

}  // namespace rdh::testing
