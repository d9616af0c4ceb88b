// sim_node: the simulator process of the DDS runtime (see nodes/runtime/sim_node.h).
#include <cmath>
#include <cstdio>

#include "nodes/run/cli.h"
#include "nodes/runtime/sim_node.h"

int main(int argc, char** argv) {
  namespace nodes = rdh::nodes;
  nodes::SimNodeOptions options;
  bool print_agents = false;
  return nodes::RunProgram(
      argc, argv,
      "The simulator over DDS: publishes observations, world state and transitions in lockstep "
      "with the agent processes.",
      /*run_folder=*/false,
      [&](CLI::App& app) {
        app.add_option("--evaluate", options.evaluate_episodes,
                       "no learner: run this many greedy episodes, print the mean return, exit")
            ->check(CLI::PositiveNumber);
        app.add_flag("--num-agents", print_agents,
                     "print the task's number of agents and exit (for scripts)");
      },
      [&](const nodes::RunConfig& config, const nodes::RunArgs&) {
        if (print_agents) {
          std::printf("%d\n", rdh::sim::Env(config.env).num_agents());
          return 0;
        }
        nodes::SimNode node(config, options);
        const double mean = node.Run();
        if (options.evaluate_episodes > 0 && std::isfinite(mean)) {
          std::printf("mean return over %d greedy episodes: %.3f\n", options.evaluate_episodes,
                      mean);
        }
        return 0;
      });
}
