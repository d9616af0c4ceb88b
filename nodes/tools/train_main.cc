// rdh_train: trains in one process (simulator, agents and learner, no DDS) and writes a run folder.
#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>

#include "nodes/base/main_guard.h"
#include "nodes/base/process.h"
#include "nodes/run/cli.h"
#include "nodes/run/network_main.h"
#include "nodes/run/progress.h"
#include "nodes/run/run_config.h"
#include "nodes/run/trainer.h"

int main(int argc, char** argv) {
  CLI::App app{
      "Train in one process (no DDS): simulator, agents and learner; writes a run folder."};
  rdh::nodes::RunArgs args;
  rdh::nodes::AddRunOptions(app, args, /*run_folder=*/true);
  rdh::nodes::AddVerboseFlag(app);
  RDH_PARSE(app, argc, argv);

  return rdh::nodes::RunNetworkMain([&] {
    const rdh::nodes::RunConfig config = rdh::nodes::ResolveRun(args);
    const std::string& out = args.out;
    const bool resume = !args.resume.empty();

    rdh::nodes::InstallStopHandlers();
    const std::atomic<bool>& stop = rdh::nodes::StopRequested();
    rdh::nodes::Trainer trainer(config, out, resume);
    std::printf("%s: %s %s on %s with %d agents, %lld env steps -> %s\n",
                resume ? "resuming" : "training", config.learner.algorithm.c_str(),
                std::string(rdh::nodes::NetworkKindName(config.policy.network)).c_str(),
                config.env.scenario.c_str(), config.env.params.num_agents,
                static_cast<long long>(config.learner.t_max), out.c_str());
    std::fflush(stdout);
    rdh::nodes::Progress progress(trainer.env_steps(), config.learner.t_max);
    trainer.Run(
        stop, [&](const rdh::nodes::LogRow& row) { progress.Row(row); },
        [&](int64_t steps) { progress.Tick(steps); });
    progress.Done();
    std::printf("%s at %lld env steps; run folder %s\n", stop ? "stopped" : "finished",
                static_cast<long long>(trainer.env_steps()), out.c_str());
    return 0;
  });
}
