#pragma once
// A node's heartbeat on its status topic (rt/<ns>/<node>/status, latched): what rdh_topic echo and
// the launch scripts read to see each process's state, version and counters.
#include <string>

#include "nodes/dds/dds.h"
#include "nodes/dds/topics.h"

namespace rdh::nodes {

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
