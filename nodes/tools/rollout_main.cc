// rdh_rollout: runs simulator episodes with a scripted or random policy, or greedily with a trained
// model in this process (the in-process side of bench/dds_bench.sh), and prints each return.
#include <ATen/Parallel.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "nodes/base/main_guard.h"
#include "nodes/base/process.h"
#include "nodes/run/agent_factory.h"
#include "nodes/run/cli.h"
#include "nodes/run/evaluation.h"
#include "nodes/run/network_main.h"
#include "nodes/run/seeds.h"
#include "sim/env.h"
#include "sim/scripted_policy.h"

int main(int argc, char** argv) {
  namespace nodes = rdh::nodes;
  CLI::App app{
      "Run simulator episodes with a scripted or random policy, or a trained model; print each "
      "return."};
  nodes::RunArgs args;
  args.config = "config/cn3.yaml";
  nodes::AddRunOptions(app, args, /*run_folder=*/false);
  int episodes = 10;
  std::string policy = "scripted";
  app.add_option("--episodes", episodes, "episodes to run")->check(CLI::PositiveNumber);
  app.add_option("--policy", policy, "scripted or random")
      ->check(CLI::IsMember({"scripted", "random"}));
  bool stats = false;
  app.add_flag("--stats", stats,
               "also print each episode's mean agent speed, force and distance from the origin "
               "(do the agents fly off?), and where the forces lie: at a corner of the action "
               "box, on the unit circle, in how many of 16 headings");
  std::string model;
  app.add_option(
      "--model", model,
      "act greedily with this model file (model.rdhw of a run; its config.yaml as --config)");
  bool libtorch = false;
  app.add_flag("--libtorch-greedy", libtorch,
               "with --model: act through LibTorch even where the fused RDHNet path applies");
  nodes::AddVerboseFlag(app);
  RDH_PARSE(app, argc, argv);

  return nodes::RunNetworkMain([&] {
    const nodes::RunConfig config = nodes::ResolveRun(args);
    rdh::sim::Env env(config.env);
    // The trained network acts as the in-process trainer's greedy evaluation does.
    nodes::ObsBatchBuilder builder(nodes::MakePolicyLayout(env), env.num_agents());
    rdh::policy::Cem cem(config.policy.cem, nodes::seeds::Acting(config.seed));
    std::shared_ptr<rdh::policy::AgentPolicy> net;
    nodes::ActFn act;
    if (!model.empty()) {
      at::set_num_threads(1);
      net = nodes::LoadRunPolicy(config, model);
      net->set_fused(!libtorch);
      act = nodes::GreedyActor(*net, cem, builder);
      policy = net->fused(cem) ? "greedy model (fused)" : "greedy model (LibTorch)";
    } else {
      act = [scripted = policy == "scripted",
             rng = rdh::sim::Rng(nodes::seeds::RandomActions(config.seed)),
             obs = rdh::sim::Observation()](const rdh::sim::Env& e,
                                            std::span<rdh::sim::Vec2> actions) mutable {
        for (int i = 0; i < e.num_agents(); ++i) {
          e.Observe(i, &obs);
          actions[i] = scripted ? rdh::sim::ScriptedAction(e.config().scenario, obs)
                                : rdh::sim::RandomAction(rng);
        }
      };
    }
    std::printf("%s: %s, %d agents, %d entities, %d-step episodes, %s policy\n",
                args.config.c_str(), env.config().scenario.c_str(), env.num_agents(),
                env.num_entities(), env.config().episode_limit, policy.c_str());
    const double start = nodes::MonotonicSeconds();
    int64_t steps = 0;
    double total = 0.0;
    // Where the forces lie, over every agent and step: both components within 5% of the box's
    // bound (a corner: sqrt 2 long, one of 4 headings), the length within 5% of 1 or more (on or
    // past the unit circle, the bound of RDHNet's actor), and the heading's sector of 16.
    constexpr int kSectors = 16;
    int64_t forces = 0, at_corner = 0, at_circle = 0, headed = 0;
    int64_t sectors[kSectors] = {};
    for (int e = 0; e < episodes; ++e) {
      double speed = 0.0, force = 0.0, spread = 0.0;
      const double ret = nodes::PlayEpisode(
          env, act, [&](const rdh::sim::Env& w, std::span<const rdh::sim::Vec2> actions, double) {
            if (actions.empty()) return;  // the reset
            ++steps;
            for (int i = 0; i < w.num_agents(); ++i) {
              const rdh::sim::Vec2 a = actions[i];
              const double length = a.norm();
              speed += w.world().state(i).vel.norm();
              force += length;
              spread += w.world().state(i).pos.norm();
              ++forces;
              at_corner += std::abs(a.x()) >= 0.95 && std::abs(a.y()) >= 0.95;
              at_circle += length >= 0.95;
              if (length > 0.05) {
                const double turn = std::atan2(a.y(), a.x()) / (2 * std::numbers::pi) + 1.0;
                // Sectors centred on multiples of 22.5 degrees: each corner mid-sector.
                ++sectors[static_cast<int>(std::floor(turn * kSectors + 0.5)) % kSectors];
                ++headed;
              }
            }
          });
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
    if (stats && forces > 0) {
      int used = 0;
      for (const int64_t c : sectors) used += headed > 0 && c * 100 >= headed;
      std::printf(
          "forces %lld: %.1f%% at a corner of the box, %.1f%% on the unit circle or past it; "
          "headings in %d of %d sectors (those with >= 1%% of the forces longer than 0.05)\n",
          static_cast<long long>(forces), 100.0 * at_corner / forces, 100.0 * at_circle / forces,
          used, kSectors);
    }
    const double seconds = nodes::MonotonicSeconds() - start;
    std::printf("%lld steps: %.1f env steps/s; per step %.3f ms\n", static_cast<long long>(steps),
                steps / seconds, 1e3 * seconds / steps);
    return 0;
  });
}
