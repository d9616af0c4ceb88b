#include "sim/scenario.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "sim/navigation.h"
#include "sim/predator_prey.h"

namespace rdh::sim {

std::string_view NavigationRewardName(NavigationReward r) {
  return r == NavigationReward::kAuthors ? "authors" : "pairs";
}

int Scenario::CountOf(EntityKind kind) const {
  return static_cast<int>(std::count_if(entities_.begin(), entities_.end(),
                                        [kind](const EntityDef& d) { return d.kind == kind; }));
}

void Scenario::ScriptedForces(const World&, Rng&, std::span<Vec2>) const {}

const std::vector<ScenarioInfo>& RegisteredScenarios() {
  static const std::vector<ScenarioInfo> kScenarios = {
      {"navigation",
       "cooperative navigation: N agents cover N landmarks (MPE simple_spread)",
       {"num_agents", "num_obstacles", "reward"},
       "cn",
       [](const ScenarioParams& p) -> std::unique_ptr<Scenario> {
         return std::make_unique<Navigation>(p);
       }},
      {"predator_prey",
       "N predators chase M scripted prey among K obstacles (MPE simple_tag)",
       {"num_agents", "num_prey", "num_obstacles"},
       "pp",
       [](const ScenarioParams& p) -> std::unique_ptr<Scenario> {
         return std::make_unique<PredatorPrey>(p);
       }},
  };
  return kScenarios;
}

const ScenarioInfo& FindScenario(std::string_view name) {
  const auto& all = RegisteredScenarios();
  for (const auto& info : all) {
    if (info.name == name) return info;
  }
  std::string known;
  for (const auto& info : all) known += (known.empty() ? "" : ", ") + info.name;
  throw std::invalid_argument("unknown scenario '" + std::string(name) + "' (known: " + known +
                              ")");
}

std::unique_ptr<Scenario> MakeScenario(std::string_view name, const ScenarioParams& params) {
  return FindScenario(name).make(params);
}

}  // namespace rdh::sim
