// agent_node: one agent's policy process of the DDS runtime (see nodes/runtime/agent_node.h).
#include "nodes/run/cli.h"
#include "nodes/runtime/agent_node.h"

int main(int argc, char** argv) {
  namespace nodes = rdh::nodes;
  nodes::AgentNodeOptions options;
  std::string model;
  bool libtorch = false;
  return nodes::RunProgram(
      argc, argv, "One agent's policy over DDS: reads its own observation, publishes its force.",
      /*run_folder=*/false,
      [&](CLI::App& app) {
        app.add_option("--agent", options.agent, "agent index (0-based)")
            ->required()
            ->check(CLI::NonNegativeNumber);
        app.add_option("--model", model,
                       "act with this model file (model.rdhw) instead of the learner's weights");
        app.add_flag("--libtorch-greedy", libtorch,
                     "act through LibTorch even where the fused RDHNet path applies");
      },
      [&](const nodes::RunConfig& config, const nodes::RunArgs&) {
        options.model = model;
        options.fused = !libtorch;
        nodes::AgentNode node(config, options);
        node.Run();
        return 0;
      });
}
