#include "sim/scripted_policy.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

namespace rdh::sim {
namespace {

double MeanReturn(const EnvConfig& config, bool scripted, int episodes) {
  Env env(config);
  Rng rng(config.seed + 1);
  std::vector<Vec2> actions(env.num_agents());
  double total = 0;
  for (int e = 0; e < episodes; ++e) {
    env.Reset();
    while (!env.done()) {
      for (int i = 0; i < env.num_agents(); ++i) {
        actions[i] = scripted ? ScriptedAction(config.scenario, env.Observe(i)) : RandomAction(rng);
      }
      total += env.Step(actions).reward;
    }
  }
  return total / episodes;
}

struct Case {
  const char* name;
  const char* scenario;
  int agents;
  ObservationFrame frame;
  double margin;  // scripted mean return must beat random by at least this much
};
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class ScriptedPolicyTest : public ::testing::TestWithParam<Case> {};

TEST_P(ScriptedPolicyTest, BeatsRandomActionsByAWideMargin) {
  const Case& c = GetParam();
  EnvConfig config;
  config.scenario = c.scenario;
  config.params.num_agents = c.agents;
  config.frame = c.frame;
  config.seed = 77;
  const double scripted = MeanReturn(config, true, 40);
  const double random = MeanReturn(config, false, 40);
  RecordProperty("scripted", std::to_string(scripted));
  RecordProperty("random", std::to_string(random));
  std::printf("%s: scripted %.2f, random %.2f\n", c.name, scripted, random);
  EXPECT_GT(scripted, random + c.margin) << "scripted " << scripted << " random " << random;
}

INSTANTIATE_TEST_SUITE_P(
    Tasks, ScriptedPolicyTest,
    ::testing::Values(Case{"cn3", "navigation", 3, ObservationFrame::kWorld, 30.0},
                      Case{"cn5", "navigation", 5, ObservationFrame::kWorld, 35.0},
                      Case{"cn3_body", "navigation", 3, ObservationFrame::kBody, 25.0},
                      Case{"pp3", "predator_prey", 3, ObservationFrame::kWorld, 80.0},
                      Case{"pp6", "predator_prey", 6, ObservationFrame::kWorld, 150.0}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(ScriptedPolicyTest, NavigationAgentsHeadForDistinctLandmarks) {
  EnvConfig config;
  config.params.num_agents = 4;
  config.seed = 3;
  Env env(config);
  std::vector<Vec2> actions(4);
  for (int s = 0; s < 25; ++s) {
    for (int i = 0; i < 4; ++i) actions[i] = ScriptedAction("navigation", env.Observe(i));
    env.Step(actions);
  }
  // After an episode every landmark has its own agent nearby.
  std::vector<int> owner(4, -1);
  for (int l = 0; l < 4; ++l) {
    for (int a = 0; a < 4; ++a) {
      if ((env.world().state(a).pos - env.world().state(4 + l).pos).norm() < 0.2) owner[l] = a;
    }
  }
  for (int l = 0; l < 4; ++l) EXPECT_GE(owner[l], 0) << "landmark " << l << " uncovered";
}

}  // namespace
}  // namespace rdh::sim
