#pragma once
// Every topic of a run under one ROS 2 namespace (docs/runtime.md).
#include <string>

#include "nodes/base/ros_names.h"

namespace rdh::nodes {

struct Topics {
  std::string ns;
  std::string Observation(int agent) const { return TopicName(ns, Agent(agent) + "/observation"); }
  std::string Action(int agent) const { return TopicName(ns, Agent(agent) + "/action"); }
  std::string Status(const std::string& node) const { return TopicName(ns, node + "/status"); }
  std::string WorldState() const { return TopicName(ns, "world/state"); }
  std::string Episodes() const { return TopicName(ns, "sim/episodes"); }
  std::string Evaluation() const { return TopicName(ns, "sim/evaluation"); }
  std::string Transitions() const { return TopicName(ns, "learner/transitions"); }
  std::string Weights() const { return TopicName(ns, "learner/policy_weights"); }
  static std::string Agent(int agent) { return "agent_" + std::to_string(agent); }
};

}  // namespace rdh::nodes
