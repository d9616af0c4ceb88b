// agent_node: one agent's policy process of the DDS runtime (see nodes/agent_node.h).
#include "nodes/base/main_guard.h"
#include "nodes/run/cli.h"
#include "nodes/run/network_main.h"
#include "nodes/runtime/agent_node.h"

int main(int argc, char** argv) {
  CLI::App app{"One agent's policy over DDS: reads its own observation, publishes its force."};
  rdh::nodes::RunArgs args;
  rdh::nodes::AddRunOptions(app, args, /*run_folder=*/false);
  rdh::nodes::AgentNodeOptions options;
  std::string model;
  app.add_option("--agent", options.agent, "agent index (0-based)")
      ->required()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--model", model,
                 "act with this model file (model.rdhw) instead of the learner's weights");
  rdh::nodes::AddVerboseFlag(app);
  RDH_PARSE(app, argc, argv);
  return rdh::nodes::RunNetworkMain([&] {
    const rdh::nodes::RunConfig config = rdh::nodes::ResolveRun(args);
    options.model = model;
    rdh::nodes::InstallStopHandlers();
    rdh::nodes::AgentNode node(config, options);
    node.Run();
    return 0;
  });
}
