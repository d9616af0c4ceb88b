// learner_node: the central learner of the DDS runtime (see nodes/runtime/learner_node.h).
#include <cstdio>

#include "nodes/run/cli.h"
#include "nodes/runtime/learner_node.h"

int main(int argc, char** argv) {
  namespace nodes = rdh::nodes;
  return nodes::RunProgram(
      argc, argv,
      "The central learner over DDS: trains on the simulator's transitions, publishes weights, "
      "writes a run folder.",
      /*run_folder=*/true, {}, [](const nodes::RunConfig& config, const nodes::RunArgs& args) {
        nodes::LearnerNode node(config, args.out, !args.resume.empty());
        std::printf("%s: %s on %s, %lld env steps -> %s\n",
                    args.resume.empty() ? "learning" : "resuming",
                    AlgorithmName(config.learner.algorithm).c_str(), config.env.scenario.c_str(),
                    static_cast<long long>(config.learner.t_max), args.out.c_str());
        std::fflush(stdout);
        node.Run();
        return 0;
      });
}
