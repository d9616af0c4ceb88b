#pragma once
// One agent's policy process. It reads only its own observation topic and the weights topic, runs
// the configured policy (a utility with CEM, or an actor) plus exploration noise in training
// episodes, and publishes its force. Weights of another version (a restarted learner may publish
// an older one) are reassembled, validated and loaded into a spare network, then swapped in
// between two steps; anything malformed is rejected and counted, and the agent keeps acting with
// its last good weights (also when the learner is gone).
//
// Several agents can share one process, as ROS 2 composes nodes in one container: each hosted
// agent keeps its own participant, topics, status and CEM stream, all under one enclave (see
// ProcessEnclave), and one thread waits for all of them (RunAgents): their samples arrive on the
// process's one receive thread and wake one waiting thread, so a step wakes fewer processes
// (bench/dds_bench.sh measures both layouts).
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "nodes/base/process.h"
#include "nodes/dds/topics.h"
#include "nodes/run/policy_input.h"
#include "nodes/run/run_config.h"
#include "nodes/runtime/status.h"
#include "nodes/runtime/weights_stream.h"
#include "policy/agent_policy.h"
#include "policy/cem.h"

namespace rdh::nodes {

struct AgentNodeOptions {
  int agent = 0;
  std::filesystem::path model;  // load these weights instead of waiting for the learner's
  bool fused = true;            // RDHNet acts on the fused path (false: through LibTorch)
  std::string enclave;          // DDS Security identity; empty: /rdh/agent_<agent>
};

// The enclave of a process hosting `agents` (at least one): /rdh/agent_<i> for one agent, else
// one for the whole process (Cyclone's access control keeps one set of permissions per process
// and domain), /rdh/agents_<lowest>-<highest> for consecutive indices and /rdh/agents_<i>_<j>...
// otherwise. launch_scripts/keystore.sh --agents-per-process makes the consecutive ones.
std::string ProcessEnclave(std::span<const int> agents);

class AgentNode {
 public:
  AgentNode(const RunConfig& config, const AgentNodeOptions& options);
  AgentNode(const AgentNode&) = delete;
  AgentNode& operator=(const AgentNode&) = delete;

  void Attach(dds::WaitSet& waitset);  // this agent's readers wake `waitset`
  void Start();   // checks the namespace (NamespaceGuard), logs what the agent runs
  void Poll();    // takes what arrived: weights, then the newest observation
  void Finish();  // publishes "stopping" and logs the agent's totals

  std::optional<uint64_t> version() const { return version_; }
  uint64_t rejected() const { return rejected_ + assembler_.rejected(); }

 private:
  void TakeWeights();
  bool Install(uint64_t version, const std::vector<uint8_t>& blob);
  void OpenActions();
  void TakeObservations();
  void Act(const msg::Observation& obs);
  void UpdateStatus();

  RunConfig config_;
  AgentNodeOptions options_;
  Topics topics_;
  PolicyLayout layout_;
  ObsBatchBuilder builder_;
  std::shared_ptr<policy::AgentPolicy> net_, spare_;
  std::string architecture_;
  policy::Cem cem_;
  dds::Participant participant_;
  NamespaceGuard guard_;
  dds::Reader<msg::Observation> observations_;
  dds::Reader<msg::PolicyWeights> weights_;
  // Created once the agent holds weights and sees a live observation writer (OpenActions).
  std::optional<dds::Writer<msg::Action>> actions_;
  StatusPublisher status_;
  WeightsAssembler assembler_;
  std::optional<uint64_t> version_;
  sim::Observation obs_;
  std::vector<float> flat_;
  uint64_t received_ = 0, rejected_ = 0, acted_ = 0;
  uint64_t chunks_received_ = 0;  // weights samples, for the log while waiting
  double act_seconds_ = 0;        // observation in -> action out, summed
  double last_waiting_log_ = 0;
};

// Runs the agents until a stop signal, one thread waiting for all of them.
void RunAgents(std::span<AgentNode* const> agents);

}  // namespace rdh::nodes
