#pragma once
// An environment instance: one scenario, one world, one seeded RNG, the episode clock, and the
// conversion between world axes and each agent's observation frame.
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "sim/rng.h"
#include "sim/scenario.h"
#include "sim/world.h"

namespace rdh::sim {

enum class ObservationFrame {
  kWorld,  // relative vectors in world axes (the paper's setting)
  kBody,   // each agent has its own heading, random per episode: it observes relative positions and
           // velocities in its body frame and its force command is read in that frame (no compass)
};
std::string_view ObservationFrameName(ObservationFrame f);

struct EnvConfig {
  std::string scenario = "navigation";  // a registered scenario name
  ScenarioParams params;
  int episode_limit = 25;  // [steps] >= 1; reaching it ends the episode, not a terminal
  ObservationFrame frame = ObservationFrame::kWorld;
  bool rotate_world = false;  // turn each episode's initial world about the origin by a random
                              // angle (positions and velocities): the rotation generalisation test
  PhysicsConfig physics;
  uint64_t seed = 0;  // seeds the world's RNG (resets, prey, headings)

  void Validate() const;  // throws std::invalid_argument
};

// What one other entity looks like from an agent, in that agent's observation frame.
struct ObservedEntity {
  EntityKind kind = EntityKind::kAgent;
  Vec2 pos = Vec2::Zero();  // [m] relative to the observing agent
  Vec2 vel = Vec2::Zero();  // [m/s] the entity's own velocity
  double radius = 0.0;      // [m]
};

// The structured observation of one agent. Entities appear in canonical order (other agents, prey,
// landmarks, obstacles), each kind's members in index order.
struct Observation {
  Vec2 own_vel = Vec2::Zero();  // [m/s] in the observation frame
  Vec2 own_pos = Vec2::Zero();  // [m] absolute position, in the observation frame's axes
  std::vector<ObservedEntity> others;
};

struct StepResult {
  double reward = 0.0;    // team reward of this transition
  bool done = false;      // the episode is over (time limit reached)
  bool terminal = false;  // a true terminal state (never in these tasks: the limit bootstraps)
};

class Env {
 public:
  explicit Env(const EnvConfig& config);

  const EnvConfig& config() const { return config_; }
  const Scenario& scenario() const { return *scenario_; }
  int num_agents() const { return scenario_->num_agents(); }
  int num_entities() const { return world_.size(); }
  int flat_obs_dim() const { return flat_obs_dim_; }
  int state_dim() const { return flat_obs_dim_ * num_agents(); }

  // Starts a new episode (drawing the initial state and, in body frame, the headings).
  void Reset();
  // Applies one action per agent in its own frame, each component clamped to [-1, 1]. Throws
  // std::invalid_argument on a wrong count or a non-finite action.
  StepResult Step(std::span<const Vec2> actions);

  int episode_step() const { return step_; }
  int episode() const { return episode_; }
  bool done() const { return step_ >= config_.episode_limit; }

  void Observe(int agent, Observation* out) const;
  Observation Observe(int agent) const;
  // The authors' flat layout: [own_vel(2), own_pos(2), landmark and obstacle positions, other
  // agents' and prey positions, their velocities], all relative to the agent except own_pos.
  void FlatObservation(int agent, std::span<float> out) const;
  // The mixer's state: every agent's flat observation, concatenated.
  void State(std::span<float> out) const;

  // Heading [rad] of each agent's body frame; all zero in world frame.
  std::span<const double> headings() const { return headings_; }
  void set_heading(int agent, double radians);
  // Rotates an agent-frame vector to world axes, and back.
  Vec2 ToWorld(int agent, const Vec2& v) const;
  Vec2 ToAgent(int agent, const Vec2& v) const;

  const World& world() const { return world_; }
  World& mutable_world() { return world_; }
  Rng& rng() { return rng_; }
  Rng& frame_rng() { return frame_rng_; }

 private:
  EnvConfig config_;
  std::unique_ptr<Scenario> scenario_;
  World world_;
  Rng rng_;
  Rng frame_rng_;  // world turns and body headings: a stream of their own, so the same seed gives
                   // the same episodes in every frame (paired rotation evaluations)
  int flat_obs_dim_ = 0;
  int step_ = 0;
  int episode_ = -1;
  std::vector<double> headings_;
  std::vector<Vec2> forces_;  // scratch
};

}  // namespace rdh::sim
