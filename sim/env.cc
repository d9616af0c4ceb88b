#include "sim/env.h"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "sim/check.h"

namespace rdh::sim {
namespace {

std::unique_ptr<Scenario> Build(const EnvConfig& config) {
  config.Validate();
  return MakeScenario(config.scenario, config.params);
}

Vec2 Rotate(const Vec2& v, double radians) {
  const double c = std::cos(radians), s = std::sin(radians);
  return Vec2(c * v.x() - s * v.y(), s * v.x() + c * v.y());
}

}  // namespace

std::string_view ObservationFrameName(ObservationFrame f) {
  return f == ObservationFrame::kWorld ? "world" : "body";
}

void EnvConfig::Validate() const {
  FindScenario(scenario);
  Require(episode_limit >= 1, "EnvConfig.episode_limit must be >= 1", episode_limit);
  physics.Validate();
}

Env::Env(const EnvConfig& config)
    : config_(config),
      scenario_(Build(config)),
      world_(config.physics, scenario_->entities()),
      rng_(config.seed),
      frame_rng_(config.seed ^ 0x6a09e667f3bcc909ULL),
      headings_(scenario_->num_agents(), 0.0),
      forces_(world_.size(), Vec2::Zero()) {
  const int static_entities =
      scenario_->CountOf(EntityKind::kLandmark) + scenario_->CountOf(EntityKind::kObstacle);
  const int moving_others = world_.size() - static_entities - 1;
  flat_obs_dim_ = 4 + 2 * static_entities + 4 * moving_others;
  Reset();
}

void Env::Reset() {
  scenario_->Reset(world_.states(), rng_);
  if (config_.rotate_world) {
    const double angle = frame_rng_.Uniform(0.0, 2.0 * std::numbers::pi);
    const Eigen::Rotation2Dd turn(angle);
    for (EntityState& e : world_.states()) {
      e.pos = turn * e.pos;
      e.vel = turn * e.vel;
    }
  }
  if (config_.frame == ObservationFrame::kBody) {
    for (double& h : headings_) h = frame_rng_.Uniform(0.0, 2.0 * std::numbers::pi);
  }
  step_ = 0;
  ++episode_;
}

void Env::set_heading(int agent, double radians) { headings_.at(agent) = radians; }

Vec2 Env::ToWorld(int agent, const Vec2& v) const {
  return headings_[agent] == 0.0 ? v : Rotate(v, headings_[agent]);
}

Vec2 Env::ToAgent(int agent, const Vec2& v) const {
  return headings_[agent] == 0.0 ? v : Rotate(v, -headings_[agent]);
}

StepResult Env::Step(std::span<const Vec2> actions) {
  const int n = num_agents();
  if (static_cast<int>(actions.size()) != n) {
    throw std::invalid_argument("Env::Step actions must have one entry per agent (" +
                                std::to_string(n) + "), got " + std::to_string(actions.size()));
  }
  if (done()) throw std::logic_error("Env::Step called after the episode ended; call Reset()");
  for (auto& f : forces_) f.setZero();
  for (int i = 0; i < n; ++i) {
    const Vec2& a = actions[i];
    if (!std::isfinite(a.x()) || !std::isfinite(a.y())) {
      throw std::invalid_argument("Env::Step action of agent " + std::to_string(i) +
                                  " must be finite, got (" + std::to_string(a.x()) + ", " +
                                  std::to_string(a.y()) + ")");
    }
    const Vec2 clamped = a.cwiseMax(-1.0).cwiseMin(1.0);
    forces_[i] = ToWorld(i, clamped) * world_.def(i).accel;
  }
  scenario_->ScriptedForces(world_, rng_, forces_);
  world_.Step(forces_);
  ++step_;
  StepResult result;
  result.reward = scenario_->Reward(world_);
  result.done = done();
  return result;
}

void Env::Observe(int agent, Observation* out) const {
  const EntityState& me = world_.state(agent);
  out->own_vel = ToAgent(agent, me.vel);
  out->own_pos = ToAgent(agent, me.pos);
  out->others.clear();
  for (int j = 0; j < world_.size(); ++j) {
    if (j == agent) continue;
    const EntityState& s = world_.state(j);
    out->others.push_back({world_.def(j).kind, ToAgent(agent, s.pos - me.pos),
                           ToAgent(agent, s.vel), world_.def(j).radius});
  }
}

Observation Env::Observe(int agent) const {
  Observation obs;
  Observe(agent, &obs);
  return obs;
}

void Env::FlatObservation(int agent, std::span<float> out) const {
  if (static_cast<int>(out.size()) != flat_obs_dim_) {
    throw std::invalid_argument("Env::FlatObservation out must have flat_obs_dim (" +
                                std::to_string(flat_obs_dim_) + ") floats, got " +
                                std::to_string(out.size()));
  }
  const EntityState& me = world_.state(agent);
  size_t k = 0;
  auto put = [&out, &k](const Vec2& v) {
    out[k++] = static_cast<float>(v.x());
    out[k++] = static_cast<float>(v.y());
  };
  put(ToAgent(agent, me.vel));
  put(ToAgent(agent, me.pos));
  auto is_static = [this](int j) { return !world_.def(j).movable; };
  for (int j = 0; j < world_.size(); ++j) {
    if (is_static(j)) put(ToAgent(agent, world_.state(j).pos - me.pos));
  }
  for (int j = 0; j < world_.size(); ++j) {
    if (j != agent && !is_static(j)) put(ToAgent(agent, world_.state(j).pos - me.pos));
  }
  for (int j = 0; j < world_.size(); ++j) {
    if (j != agent && !is_static(j)) put(ToAgent(agent, world_.state(j).vel));
  }
}

void Env::State(std::span<float> out) const {
  if (static_cast<int>(out.size()) != state_dim()) {
    throw std::invalid_argument("Env::State out must have state_dim (" +
                                std::to_string(state_dim()) + ") floats, got " +
                                std::to_string(out.size()));
  }
  for (int i = 0; i < num_agents(); ++i) {
    FlatObservation(i, out.subspan(static_cast<size_t>(i) * flat_obs_dim_, flat_obs_dim_));
  }
}

}  // namespace rdh::sim
