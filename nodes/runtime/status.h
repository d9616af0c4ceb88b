#pragma once
// A node's heartbeat on its status topic (rt/<ns>/<node>/status, latched): what rdh_topic echo and
// the launch scripts read to see each process's state, version and counters.
#include <string>

#include "nodes/dds/dds.h"
#include "nodes/dds/topics.h"

namespace rdh::nodes {

// NodeStatus.state's values (the message's STATE_ constants): starting until set up, then ready,
// running while stepping or training (the simulator; the learner once it has accepted an
// episode), stopping on a signal, done at the budget.
namespace node_state {
inline constexpr const char* kStarting = rdhnet_msgs_msg_NodeStatus_Constants_STATE_STARTING;
inline constexpr const char* kReady = rdhnet_msgs_msg_NodeStatus_Constants_STATE_READY;
inline constexpr const char* kRunning = rdhnet_msgs_msg_NodeStatus_Constants_STATE_RUNNING;
inline constexpr const char* kStopping = rdhnet_msgs_msg_NodeStatus_Constants_STATE_STOPPING;
inline constexpr const char* kDone = rdhnet_msgs_msg_NodeStatus_Constants_STATE_DONE;
}  // namespace node_state

// Publish() on every change, Tick() at most 1 Hz.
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

}  // namespace rdh::nodes
