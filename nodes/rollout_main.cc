// rdh_rollout: runs simulator episodes with a scripted or random policy, or greedily with a trained
// model in this process (the in-process side of bench/dds_bench.sh), and prints each return.
#include <torch/torch.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <exception>
#include <vector>

#include "nodes/evaluation.h"
#include "nodes/main_guard.h"
#include "nodes/policy_input.h"
#include "nodes/run_config.h"
#include "policy/allocator.h"
#include "policy/cem.h"
#include "sim/env.h"
#include "sim/scripted_policy.h"

int main(int argc, char** argv) {
  rdh::policy::KeepTensorMemoryInProcess();
  CLI::App app{
      "Run simulator episodes with a scripted or random policy, or a trained model; print each "
      "return."};
  std::string config_path = "config/cn3.yaml";
  std::vector<std::string> overrides;
  int episodes = 10;
  std::string policy = "scripted";
  app.add_option("--config", config_path, "YAML preset")->check(CLI::ExistingFile);
  app.add_option("--set", overrides, "override a config value, key=value (repeatable)");
  app.add_option("--episodes", episodes, "episodes to run")->check(CLI::PositiveNumber);
  app.add_option("--policy", policy, "scripted or random")
      ->check(CLI::IsMember({"scripted", "random"}));
  bool stats = false;
  app.add_flag("--stats", stats,
               "also print each episode's mean agent speed, force and distance "
               "from the origin (do the agents fly off?)");
  std::string model;
  app.add_option(
      "--model", model,
      "act greedily with this model file (model.rdhw of a run; its config.yaml as --config)");
  rdh::nodes::AddVerboseFlag(app);
  RDH_PARSE(app, argc, argv);

  return rdh::nodes::RunMain([&] {
    const rdh::nodes::RunConfig config = rdh::nodes::LoadRunConfig(config_path, overrides);
    rdh::sim::Env env(config.env);
    rdh::sim::Rng policy_rng(config.seed ^ 0x5eed);
    std::vector<rdh::sim::Vec2> actions(env.num_agents());
    rdh::sim::Observation obs;
    double total = 0.0;
    // The trained network, acting as the in-process trainer's greedy evaluation does.
    const rdh::nodes::PolicyLayout layout = rdh::nodes::MakePolicyLayout(env);
    rdh::nodes::ObsBatchBuilder builder(layout, env.num_agents());
    std::shared_ptr<rdh::policy::AgentPolicy> net;
    rdh::policy::Cem cem(config.policy.cem, config.seed + 3);
    if (!model.empty()) {
      torch::set_num_threads(1);
      net = rdh::nodes::LoadRunPolicy(config, model);
      policy = "greedy model";
    }
    std::printf("%s: %s, %d agents, %d entities, %d-step episodes, %s policy\n",
                config_path.c_str(), env.config().scenario.c_str(), env.num_agents(),
                env.num_entities(), env.config().episode_limit, policy.c_str());
    const auto start = std::chrono::steady_clock::now();
    int64_t steps = 0;
    for (int e = 0; e < episodes; ++e) {
      env.Reset();
      double ret = 0.0, speed = 0.0, force = 0.0, spread = 0.0;
      while (!env.done()) {
        if (net) {
          torch::NoGradGuard no_grad;
          for (int i = 0; i < env.num_agents(); ++i) builder.Set(i, env, i);
          const torch::Tensor a = net->Greedy(builder.Batch(env.num_agents()), cem).contiguous();
          for (int i = 0; i < env.num_agents(); ++i) {
            actions[i] = rdh::sim::Vec2(a.data_ptr<float>()[2 * i], a.data_ptr<float>()[2 * i + 1]);
          }
        } else {
          for (int i = 0; i < env.num_agents(); ++i) {
            env.Observe(i, &obs);
            actions[i] = policy == "scripted" ? rdh::sim::ScriptedAction(env.config().scenario, obs)
                                              : rdh::sim::RandomAction(policy_rng);
          }
        }
        ret += env.Step(actions).reward;
        ++steps;
        for (int i = 0; i < env.num_agents(); ++i) {
          speed += env.world().state(i).vel.norm();
          force += actions[i].norm();
          spread += env.world().state(i).pos.norm();
        }
      }
      total += ret;
      std::printf("episode %d return %.3f\n", e, ret);
      if (stats) {
        const double n = static_cast<double>(env.num_agents()) * env.config().episode_limit;
        std::printf(
            "episode %d agents: mean speed %.3f m/s, mean |action| %.3f, mean distance "
            "from the origin %.3f m\n",
            e, speed / n, force / n, spread / n);
      }
      std::fflush(stdout);
    }
    std::printf("mean return over %d episodes: %.3f\n", episodes, total / episodes);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%lld steps: %.1f env steps/s; per step %.3f ms\n", static_cast<long long>(steps),
                steps / seconds, 1e3 * seconds / steps);
    return 0;
  });
}
