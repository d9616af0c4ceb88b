#include "nodes/tools/topic/verb.h"

namespace rdh::nodes::topic {

std::string Discovering::TopicName(const std::string& dds) const {
  return ros2 ? inspect::Ros2TopicName(dds) : dds;
}

std::string Discovering::TypeName(const std::string& dds) const {
  return ros2 ? inspect::Ros2TypeName(dds) : dds;
}

void AddDiscovering(CLI::App* app, Discovering& d) {
  app->add_option("--wait", d.wait,
                  "discovery time [s] (echo, hz, bw, delay: the longest wait for a publisher)");
  app->add_flag("--ros2", d.ros2,
                "print ROS 2 names and types (/world/state, rdhnet_msgs/msg/WorldState)");
}

void AddTopic(CLI::App* app, std::string& topic) {
  app->add_option("topic", topic, "rt/world/state (DDS) or /world/state (ROS 2)")->required();
}

void AddReading(CLI::App* app, Reading& r) {
  AddTopic(app, r.topic);
  app->add_option("--duration", r.duration, "stop after this many seconds");
  app->add_option("--qos-reliability", r.reliability,
                  "the reader's reliability (default: the writers')")
      ->check(CLI::IsMember({"reliable", "best_effort"}));
}

inspect::Subscription SubscribeTo(dds::Participant& p, const Reading& r, const Discovering& d,
                                  bool raw) {
  const inspect::TopicArg arg(r.topic);
  const auto [topic, writers] = inspect::EndpointsOf(p, arg, d.wait, /*writers_only=*/true);
  if (writers.empty()) inspect::ThrowNotFound(arg, d.wait, "has no publisher in");
  return inspect::ReaderFor(p, topic, writers, {raw, r.reliability});
}

}  // namespace rdh::nodes::topic
