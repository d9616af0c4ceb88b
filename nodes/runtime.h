#pragma once
// What the three DDS nodes share: the topic names of a run, stop signals, the heartbeat, and the
// chunked weights stream (publisher and the reassembly that rejects anything malformed).
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "nodes/dds.h"

namespace rdh::nodes {

// Every topic of a run under one ROS 2 namespace.
struct Topics {
  std::string ns;
  std::string Observation(int agent) const {
    return dds::TopicName(ns, Agent(agent) + "/observation");
  }
  std::string Action(int agent) const { return dds::TopicName(ns, Agent(agent) + "/action"); }
  std::string Status(const std::string& node) const { return dds::TopicName(ns, node + "/status"); }
  std::string WorldState() const { return dds::TopicName(ns, "world/state"); }
  std::string Episodes() const { return dds::TopicName(ns, "sim/episodes"); }
  std::string Evaluation() const { return dds::TopicName(ns, "sim/evaluation"); }
  std::string Transitions() const { return dds::TopicName(ns, "learner/transitions"); }
  std::string Weights() const { return dds::TopicName(ns, "learner/policy_weights"); }
  static std::string Agent(int agent) { return "agent_" + std::to_string(agent); }
};

// SIGINT / SIGTERM set the flag the node loops poll (they wait in slices of <= 100 ms).
void InstallStopHandlers();
const std::atomic<bool>& StopRequested();

double MonotonicSeconds();

// One line on stderr, "[node] message" (printf format).
template <typename... Args>
void NodeLog(const std::string& node, const char* fmt, Args... args) {
  std::fprintf(stderr, "[%s] ", node.c_str());
  std::fprintf(stderr, fmt, args...);
  std::fprintf(stderr, "\n");
}

// A node's heartbeat on rt/<ns>/<node>/status: Publish() on every change, Tick() at most 1 Hz.
class StatusPublisher {
 public:
  StatusPublisher(dds::Participant& p, const Topics& topics, const std::string& node);
  msg::NodeStatus& status() { return status_; }
  void SetState(const std::string& state);
  void Publish();
  void Tick();

 private:
  dds::Participant* participant_;
  dds::Writer<msg::NodeStatus> writer_;
  std::string node_, state_;
  msg::NodeStatus status_{};
  double start_, last_ = -1e9;
};

// Splits a weights blob into chunks of at most kWeightsChunkBytes (samples around 1-2 MiB or less
// stay fast on loopback; 10 MiB ones overflow socket buffers) and writes them in order, at most
// dds::kWeightsHistory of them.
inline constexpr uint32_t kWeightsChunkBytes = 512 * 1024;
void PublishWeights(const dds::Writer<msg::PolicyWeights>& writer, uint64_t version,
                    const std::string& architecture, const std::vector<uint8_t>& blob);

// Reassembles chunks into complete blobs. Chunks of the version in use are ignored; chunks that
// contradict their version's header (size, count, index) or the expected architecture are
// rejected and counted. A few incomplete versions are kept at a time.
class WeightsAssembler {
 public:
  explicit WeightsAssembler(std::string architecture) : architecture_(std::move(architecture)) {}
  // A complete blob of a version other than `current` (if this chunk completed one).
  struct Complete {
    uint64_t version;
    std::vector<uint8_t> blob;
  };
  std::optional<Complete> Add(const msg::PolicyWeights& chunk, std::optional<uint64_t> current);
  uint64_t rejected() const { return rejected_; }
  // The reason of the last rejection (for the log).
  const std::string& last_error() const { return last_error_; }
  void Reject(const std::string& why);
  // The versions begun and not complete, as "v3: 1 of 3 chunks, ..." (empty if none).
  std::string Pending() const;

 private:
  struct Partial {
    uint32_t num_chunks = 0, total_size = 0;
    std::vector<std::vector<uint8_t>> chunks;
    std::vector<bool> got;
    uint32_t have = 0;
  };
  std::string architecture_;
  std::map<uint64_t, Partial> partial_;
  uint64_t rejected_ = 0;
  std::string last_error_;
};

}  // namespace rdh::nodes
