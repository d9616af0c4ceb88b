#pragma once
// A Scenario is the constant description of a task (OpenSpiel's Game): which entities exist, how an
// episode starts, what the scripted entities do and what the team is rewarded. The mutable state
// lives in a World; an Env ties the two together.
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sim/rng.h"
#include "sim/world.h"

namespace rdh::sim {

enum class NavigationReward {
  kAuthors,  // -sum_l min_i |p_i - l| - #{a : |p_a - p_0| < r_a + r_0} (counts agent 0 itself)
  kPairs,    // -sum_l min_i |p_i - l| - #{colliding pairs: agent-agent and agent-obstacle}
};
std::string_view NavigationRewardName(NavigationReward r);

// Parameters of every scenario; each scenario uses the subset it lists in ScenarioInfo::params.
struct ScenarioParams {
  int num_agents = 3;  // learning agents (navigation: agents; predator_prey: predators), >= 1
  int num_prey = -1;   // predator_prey: scripted prey, >= 1; -1 = the paper's table (N/3, >= 1)
  int num_obstacles =
      -1;  // immovable colliding obstacles, >= 0; -1 = default (cn 0, pp 2 per prey)
  NavigationReward reward = NavigationReward::kAuthors;  // navigation only
};

class Scenario {
 public:
  virtual ~Scenario() = default;

  virtual std::string_view name() const = 0;
  int num_agents() const { return num_agents_; }
  // Entities in canonical order: learning agents [0, num_agents), then prey, landmarks, obstacles.
  const std::vector<EntityDef>& entities() const { return entities_; }
  int CountOf(EntityKind kind) const;

  // Draws the initial positions and velocities of every entity.
  virtual void Reset(std::span<EntityState> states, Rng& rng) const = 0;
  // Adds the forces of scripted entities (prey) to `forces`; the agents' entries are already set.
  virtual void ScriptedForces(const World& world, Rng& rng, std::span<Vec2> forces) const;
  // The team reward of the transition that led to `world`.
  virtual double Reward(const World& world) const = 0;

 protected:
  int num_agents_ = 0;
  std::vector<EntityDef> entities_;
};

// The registry: scenarios are created by name.
// The one list of scenarios: every name, label and constructor comes from here.
struct ScenarioInfo {
  std::string name;
  std::string description;
  std::vector<std::string> params;  // the ScenarioParams fields this scenario reads
  std::string task_prefix;          // the paper's task label before the team size: cn3, pp6
  std::unique_ptr<Scenario> (*make)(const ScenarioParams&);
};
const std::vector<ScenarioInfo>& RegisteredScenarios();
const ScenarioInfo& FindScenario(std::string_view name);  // throws, listing the known names
std::unique_ptr<Scenario> MakeScenario(std::string_view name, const ScenarioParams& params);

}  // namespace rdh::sim
