// rdh_train: trains in one process (simulator, agents and learner, no DDS) and writes a run folder.
#include <CLI/CLI.hpp>

#include <atomic>
#include <cmath>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <filesystem>

#include "nodes/progress.h"
#include "nodes/main_guard.h"
#include "nodes/run_config.h"
#include "nodes/trainer.h"
#include "policy/allocator.h"

namespace {

std::atomic<bool> g_stop{false};
void OnSignal(int) { g_stop.store(true); }

std::string DefaultRunDir(const std::string& config_path, uint64_t seed) {
  const std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
  return "runs/" + std::filesystem::path(config_path).stem().string() + "-s" +
         std::to_string(seed) + "-" + stamp;
}

}  // namespace

int main(int argc, char** argv) {
  rdh::policy::KeepTensorMemoryInProcess();
  CLI::App app{"Train in one process (no DDS): simulator, agents and learner; writes a run folder."};
  std::string config_path, out, resume;
  std::vector<std::string> overrides;
  int64_t seed = -1;
  app.add_option("--config", config_path, "YAML preset, e.g. config/cn3.yaml");
  app.add_option("--seed", seed, "master seed (overrides the preset's)")->check(CLI::NonNegativeNumber);
  app.add_option("--out", out, "run folder (default runs/<preset>-s<seed>-<time>)");
  app.add_option("--set", overrides, "override a config value, key=value (repeatable)");
  app.add_option("--resume", resume, "continue the run in this folder from its checkpoint");
  CLI11_PARSE(app, argc, argv);

  return rdh::nodes::RunMain([&] {
    if (resume.empty() && config_path.empty()) {
      throw rdh::nodes::ConfigError("give --config PRESET (or --resume RUN_DIR)");
    }
    if (!resume.empty()) {
      if (!config_path.empty() || !out.empty() || seed >= 0) {
        throw rdh::nodes::ConfigError("--resume takes the run's own config.yaml: drop --config, --out and --seed (use --set to change a value)");
      }
      config_path = (std::filesystem::path(resume) / "config.yaml").string();
      out = resume;
    }
    if (seed >= 0) overrides.push_back("seed=" + std::to_string(seed));
    const rdh::nodes::RunConfig config = rdh::nodes::LoadRunConfig(config_path, overrides);
    if (out.empty()) out = DefaultRunDir(config_path, config.seed);

    std::signal(SIGINT, OnSignal);
    std::signal(SIGTERM, OnSignal);
    rdh::nodes::Trainer trainer(config, out, !resume.empty());
    std::printf("%s: %s %s on %s with %d agents, %lld env steps -> %s\n",
                resume.empty() ? "training" : "resuming", config.learner.algorithm.c_str(),
                std::string(rdh::nodes::NetworkKindName(config.policy.network)).c_str(),
                config.env.scenario.c_str(), config.env.params.num_agents,
                static_cast<long long>(config.learner.t_max), out.c_str());
    std::fflush(stdout);
    rdh::nodes::Progress progress(trainer.env_steps(), config.learner.t_max);
    trainer.Run(
        g_stop, [&](const rdh::nodes::LogRow& row) { progress.Row(row); },
        [&](int64_t steps) { progress.Tick(steps); });
    progress.Done();
    std::printf("%s at %lld env steps; run folder %s\n", g_stop ? "stopped" : "finished",
                static_cast<long long>(trainer.env_steps()), out.c_str());
    return 0;
  });
}
