// sim_node: the simulator process of the DDS runtime (see nodes/runtime/sim_node.h).
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "nodes/dds/topics.h"
#include "nodes/run/cli.h"
#include "nodes/runtime/sim_node.h"
#include "nodes/runtime/status.h"

int main(int argc, char** argv) {
  namespace nodes = rdh::nodes;
  nodes::SimNodeOptions options;
  bool print_agents = false;
  std::string check_roles;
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
        app.add_option("--check-namespace", check_roles,
                       "ROLES (comma-separated, e.g. sim,learner): exit 0 if the namespace has "
                       "no live process in these roles and no live simulator or learner of "
                       "another run (RDH_RUN), else exit 2 naming it (for scripts)");
      },
      [&](const nodes::RunConfig& config, const nodes::RunArgs&) {
        if (print_agents) {
          std::printf("%d\n", rdh::sim::Env(config.env).num_agents());
          return 0;
        }
        if (!check_roles.empty()) {
          std::vector<std::string> roles;
          std::stringstream in(check_roles);
          for (std::string r; std::getline(in, r, ',');) roles.push_back(r);
          // With DDS Security it authenticates as the simulator (statuses are readable by any
          // identity of the keystore).
          nodes::dds::Participant participant("check", nodes::dds::DomainFromEnvironment(),
                                              "/rdh/sim");
          nodes::NamespaceGuard guard(participant, nodes::Topics{config.runtime.ns}, roles);
          guard.WaitSettled();  // throws InputError (exit 2) on a live run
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
