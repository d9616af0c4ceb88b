// rdh_train: trains in one process (simulator, agents and learner, no DDS) and writes a run folder.
#include <cstdio>

#include "nodes/base/process.h"
#include "nodes/run/cli.h"
#include "nodes/run/progress.h"
#include "nodes/run/trainer.h"

int main(int argc, char** argv) {
  namespace nodes = rdh::nodes;
  return nodes::RunProgram(
      argc, argv,
      "Train in one process (no DDS): simulator, agents and learner; writes a run folder.",
      /*run_folder=*/true, {}, [](const nodes::RunConfig& config, const nodes::RunArgs& args) {
        const bool resume = !args.resume.empty();
        nodes::Trainer trainer(config, args.out, resume);
        std::printf("%s: %s %s on %s with %d agents, %lld env steps -> %s\n",
                    resume ? "resuming" : "training",
                    AlgorithmName(config.learner.algorithm).c_str(),
                    std::string(nodes::NetworkKindName(config.policy.network)).c_str(),
                    config.env.scenario.c_str(), config.env.params.num_agents,
                    static_cast<long long>(config.learner.t_max), args.out.c_str());
        std::fflush(stdout);
        nodes::Progress progress(trainer.env_steps(), config.learner.t_max);
        const std::atomic<bool>& stop = nodes::StopRequested();
        trainer.Run(
            stop, [&](const nodes::LogRow& row) { progress.Row(row); },
            [&](int64_t steps) { progress.Tick(steps); });
        progress.Done();
        std::printf("%s at %lld env steps; run folder %s\n", stop ? "stopped" : "finished",
                    static_cast<long long>(trainer.env_steps()), args.out.c_str());
        return 0;
      });
}
