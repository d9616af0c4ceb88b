// rdh_topic: inspect a DDS domain the way `ros2 topic` does, with no ROS 2 installation.
//   list            every topic in the domain (-t: with its type; from discovery: any vendor's)
//   info TOPIC      its type, and each publisher / subscriber with participant and QoS
//   echo TOPIC      print samples of the project's types readably (any other type, or --raw:
//                   its serialized bytes)
//   hz / bw / delay TOPIC   its publishing rate, bandwidth, samples' age on arrival (any type)
//   type TOPIC      its type; find TYPE: the topics of that type
//   pub TOPIC VALUES  publish an observation or an action written as YAML, like `ros2 topic pub`
//   node list / info NAME   the domain's nodes, like `ros2 node`
//   interface list / show TYPE   the project's message definitions, like `ros2 interface`
//   bag record / info / play   record to an MCAP file, describe one, play it, like `ros2 bag`
//   bridge          serve the domain live to Foxglove (its WebSocket protocol) and to a browser
// TOPIC is a DDS name (rt/agent_0/observation) or a ROS 2 one (/agent_0/observation); --ros2
// prints ROS 2 names and types (rdhnet_msgs/msg/Observation). Each verb is a file of
// nodes/tools/topic/; a mistake in what is given exits 2 with one line (nodes/base/main_guard.h).
#include <memory>
#include <optional>
#include <vector>

#include "nodes/base/main_guard.h"
#include "nodes/base/process.h"
#include "nodes/tools/topic/verb.h"

int main(int argc, char** argv) {
  using namespace rdh::nodes;
  using inspect::Measure;
  CLI::App app{
      "Inspect the DDS domain like `ros2 topic` (domain: $ROS_DOMAIN_ID, config: "
      "$CYCLONEDDS_URI)."};
  app.require_subcommand(1);
  std::vector<std::unique_ptr<topic::Verb>> verbs;
  verbs.push_back(topic::MakeList());
  verbs.push_back(topic::MakeInfo());
  verbs.push_back(topic::MakeEcho());
  verbs.push_back(topic::MakeRate(Measure::kRate));
  verbs.push_back(topic::MakeRate(Measure::kBandwidth));
  verbs.push_back(topic::MakeRate(Measure::kDelay));
  verbs.push_back(topic::MakeType());
  verbs.push_back(topic::MakeFind());
  verbs.push_back(topic::MakePub());
  verbs.push_back(topic::MakeBag());
  verbs.push_back(topic::MakeBridge());
  verbs.push_back(topic::MakeNode());
  verbs.push_back(topic::MakeInterface());
  std::vector<CLI::App*> commands;
  for (const auto& v : verbs) commands.push_back(v->Add(app));
  RDH_PARSE(app, argc, argv);
  return RunMain([&] {
    for (size_t i = 0; i < verbs.size(); ++i) {
      if (!*commands[i]) continue;
      topic::Verb& verb = *verbs[i];
      verb.Prepare();
      if (!verb.UsesDds()) return verb.Run(nullptr);
      InstallStopHandlers();
      dds::Participant p("rdh_topic", dds::DomainFromEnvironment(), "/rdh/viewer");
      return verb.Run(&p);
    }
    return 2;  // not reached: CLI11 requires one subcommand
  });
}
