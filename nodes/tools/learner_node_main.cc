// learner_node: the central learner of the DDS runtime (see nodes/learner_node.h).
#include <cstdio>

#include "nodes/base/main_guard.h"
#include "nodes/run/cli.h"
#include "nodes/run/network_main.h"
#include "nodes/runtime/learner_node.h"

int main(int argc, char** argv) {
  CLI::App app{
      "The central learner over DDS: trains on the simulator's transitions, publishes weights, "
      "writes a run folder."};
  rdh::nodes::RunArgs args;
  rdh::nodes::AddRunOptions(app, args, /*run_folder=*/true);
  rdh::nodes::AddVerboseFlag(app);
  RDH_PARSE(app, argc, argv);
  return rdh::nodes::RunNetworkMain([&] {
    const rdh::nodes::RunConfig config = rdh::nodes::ResolveRun(args);
    rdh::nodes::InstallStopHandlers();
    rdh::nodes::LearnerNode node(config, args.out, !args.resume.empty());
    std::printf("%s: %s on %s, %lld env steps -> %s\n",
                args.resume.empty() ? "learning" : "resuming", config.learner.algorithm.c_str(),
                config.env.scenario.c_str(), static_cast<long long>(config.learner.t_max),
                args.out.c_str());
    std::fflush(stdout);
    node.Run();
    return 0;
  });
}
