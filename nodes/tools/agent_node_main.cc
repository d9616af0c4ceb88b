// agent_node: the policy process of one agent, or of several composed in one process, in the DDS
// runtime (see nodes/runtime/agent_node.h).
#include <memory>
#include <set>
#include <vector>

#include "nodes/run/cli.h"
#include "nodes/runtime/agent_node.h"

int main(int argc, char** argv) {
  namespace nodes = rdh::nodes;
  std::vector<int> agents;
  std::string model;
  std::string enclave;
  bool libtorch = false;
  return nodes::RunProgram(
      argc, argv, "Agents' policies over DDS: each reads its own observation, publishes its force.",
      /*run_folder=*/false,
      [&](CLI::App& app) {
        app.add_option("--agent", agents,
                       "agent index (0-based); several (--agent 0,1,2 or repeated) run those "
                       "agents composed in this one process, each with its own participant, "
                       "topics and status")
            ->required()
            ->delimiter(',')
            ->check(CLI::NonNegativeNumber);
        app.add_option("--model", model,
                       "act with this model file (model.rdhw) instead of the learner's weights");
        app.add_option("--enclave", enclave,
                       "DDS Security enclave of this process (default /rdh/agent_<i>; for "
                       "several agents one for all, /rdh/agents_<lowest>-<highest>; "
                       "ROS_SECURITY_ENCLAVE_OVERRIDE overrides both)");
        app.add_flag("--libtorch-greedy", libtorch,
                     "act through LibTorch even where the fused RDHNet path applies");
      },
      [&](const nodes::RunConfig& config, const nodes::RunArgs&) {
        std::set<int> seen;
        for (int a : agents) {
          if (!seen.insert(a).second) {
            throw nodes::ConfigError("--agent " + std::to_string(a) + " is given twice");
          }
        }
        if (enclave.empty()) enclave = nodes::ProcessEnclave(agents);
        std::vector<std::unique_ptr<nodes::AgentNode>> hosted;
        std::vector<nodes::AgentNode*> run;
        for (int a : agents) {
          hosted.push_back(std::make_unique<nodes::AgentNode>(
              config, nodes::AgentNodeOptions{
                          .agent = a, .model = model, .fused = !libtorch, .enclave = enclave}));
          run.push_back(hosted.back().get());
        }
        nodes::RunAgents(run);
        return 0;
      });
}
