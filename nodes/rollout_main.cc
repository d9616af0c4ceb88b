// rdh_rollout: runs simulator episodes with a scripted or random policy and prints each return.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <vector>

#include "nodes/main_guard.h"
#include "nodes/run_config.h"
#include "sim/env.h"
#include "sim/scripted_policy.h"

int main(int argc, char** argv) {
  CLI::App app{"Run simulator episodes with a scripted or random policy; print each return."};
  std::string config_path = "config/cn3.yaml";
  std::vector<std::string> overrides;
  int episodes = 10;
  std::string policy = "scripted";
  app.add_option("--config", config_path, "YAML preset")->check(CLI::ExistingFile);
  app.add_option("--set", overrides, "override a config value, key=value (repeatable)");
  app.add_option("--episodes", episodes, "episodes to run")->check(CLI::PositiveNumber);
  app.add_option("--policy", policy, "scripted or random")->check(CLI::IsMember({"scripted", "random"}));
  CLI11_PARSE(app, argc, argv);

  return rdh::nodes::RunMain([&] {
    const rdh::nodes::RunConfig config = rdh::nodes::LoadRunConfig(config_path, overrides);
    rdh::sim::Env env(config.env);
    rdh::sim::Rng policy_rng(config.seed ^ 0x5eed);
    std::vector<rdh::sim::Vec2> actions(env.num_agents());
    rdh::sim::Observation obs;
    double total = 0.0;
    std::printf("%s: %s, %d agents, %d entities, %d-step episodes, %s policy\n",
                config_path.c_str(), env.config().scenario.c_str(), env.num_agents(),
                env.num_entities(), env.config().episode_limit, policy.c_str());
    for (int e = 0; e < episodes; ++e) {
      env.Reset();
      double ret = 0.0;
      while (!env.done()) {
        for (int i = 0; i < env.num_agents(); ++i) {
          env.Observe(i, &obs);
          actions[i] = policy == "scripted" ? rdh::sim::ScriptedAction(env.config().scenario, obs)
                                            : rdh::sim::RandomAction(policy_rng);
        }
        ret += env.Step(actions).reward;
      }
      total += ret;
      std::printf("episode %d return %.3f\n", e, ret);
      std::fflush(stdout);
    }
    std::printf("mean return over %d episodes: %.3f\n", episodes, total / episodes);
    return 0;
  });
}
