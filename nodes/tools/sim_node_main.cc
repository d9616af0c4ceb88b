// sim_node: the simulator process of the DDS runtime (see nodes/sim_node.h).
#include <cmath>
#include <cstdio>

#include "nodes/base/main_guard.h"
#include "nodes/run/cli.h"
#include "nodes/runtime/sim_node.h"

int main(int argc, char** argv) {
  CLI::App app{
      "The simulator over DDS: publishes observations, world state and transitions in lockstep "
      "with the agent processes."};
  rdh::nodes::RunArgs args;
  rdh::nodes::AddRunOptions(app, args, /*run_folder=*/false);
  rdh::nodes::SimNodeOptions options;
  app.add_option("--evaluate", options.evaluate_episodes,
                 "no learner: run this many greedy episodes, print the mean return, exit")
      ->check(CLI::PositiveNumber);
  bool print_agents = false;
  app.add_flag("--num-agents", print_agents,
               "print the task's number of agents and exit (for scripts)");
  RDH_PARSE(app, argc, argv);
  return rdh::nodes::RunMain([&] {
    const rdh::nodes::RunConfig config = rdh::nodes::ResolveRun(args);
    if (print_agents) {
      std::printf("%d\n", rdh::sim::Env(config.env).num_agents());
      return 0;
    }
    rdh::nodes::InstallStopHandlers();
    rdh::nodes::SimNode node(config, options);
    const double mean = node.Run();
    if (options.evaluate_episodes > 0 && std::isfinite(mean)) {
      std::printf("mean return over %d greedy episodes: %.3f\n", options.evaluate_episodes, mean);
    }
    return 0;
  });
}
