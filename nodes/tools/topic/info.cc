// `rdh_topic info TOPIC`: its type, and each publisher / subscriber with participant and QoS;
// `type TOPIC`: its type; `find TYPE`: the topics of that type.
#include <algorithm>
#include <cstdio>
#include <set>

#include "nodes/tools/topic/verb.h"

namespace rdh::nodes::topic {
namespace {

using inspect::Endpoint;

class Info : public Verb {
 public:
  CLI::App* Add(CLI::App& app) override {
    CLI::App* c =
        app.add_subcommand("info", "a topic's type, publishers, subscribers and their QoS");
    c->add_flag("-v,--verbose", verbose_,
                "every endpoint's reliability, durability, history, liveliness, deadline");
    AddTopic(c, topic_);
    AddDiscovering(c, d_);
    return c;
  }

  int Run(dds::Participant* p) override {
    const inspect::TopicArg arg(topic_);
    const auto [topic, found] = inspect::EndpointsOf(*p, arg, d_.wait);
    if (found.empty()) inspect::ThrowNotFound(arg, d_.wait);
    std::printf("Topic: %s\nType: %s\n", d_.TopicName(topic).c_str(),
                d_.TypeName(found[0].type).c_str());
    for (bool writer : {true, false}) {
      const auto count = std::count_if(found.begin(), found.end(),
                                       [&](const Endpoint& e) { return e.writer == writer; });
      std::printf("%s count: %ld\n", writer ? "Publisher" : "Subscription",
                  static_cast<long>(count));
      for (const Endpoint& e : found) {
        if (e.writer != writer) continue;
        std::printf("  participant: %s\n", e.participant.c_str());
        if (verbose_) {
          std::printf(
              "    Reliability: %s\n    Durability: %s\n    History: %s\n    Liveliness: %s\n"
              "    Deadline: %s\n",
              e.reliability.c_str(), e.durability.c_str(), e.history.c_str(), e.liveliness.c_str(),
              e.deadline.c_str());
        } else {
          std::printf("    QoS: %s, %s, %s\n", e.reliability.c_str(), e.durability.c_str(),
                      e.history.c_str());
        }
      }
    }
    return 0;
  }

 private:
  Discovering d_;
  std::string topic_;
  bool verbose_ = false;
};

// `ros2 topic type`: the topic's type (each of them, if its endpoints disagree).
class Type : public Verb {
 public:
  CLI::App* Add(CLI::App& app) override {
    CLI::App* c = app.add_subcommand("type", "print a topic's type");
    AddTopic(c, topic_);
    AddDiscovering(c, d_);
    return c;
  }

  int Run(dds::Participant* p) override {
    const inspect::TopicArg arg(topic_);
    std::set<std::string> types;
    for (const Endpoint& e : inspect::EndpointsOf(*p, arg, d_.wait).endpoints)
      types.insert(d_.TypeName(e.type));
    if (types.empty()) inspect::ThrowNotFound(arg, d_.wait);
    for (const std::string& t : types) std::printf("%s\n", t.c_str());
    return 0;
  }

 private:
  Discovering d_;
  std::string topic_;
};

// `ros2 topic find`: every topic of a type, given by its DDS name
// (rdhnet_msgs::msg::dds_::Action_) or its ROS 2 one (rdhnet_msgs/msg/Action); none is no error.
class Find : public Verb {
 public:
  CLI::App* Add(CLI::App& app) override {
    CLI::App* c = app.add_subcommand("find", "list the topics of a type");
    c->add_option("type", type_,
                  "rdhnet_msgs/msg/Action (ROS 2) or rdhnet_msgs::msg::dds_::Action_")
        ->required();
    AddDiscovering(c, d_);
    return c;
  }

  int Run(dds::Participant* p) override {
    std::set<std::string> topics;
    for (const Endpoint& e : inspect::Discover(*p, d_.wait).endpoints) {
      if (e.type == type_ || inspect::Ros2TypeName(e.type) == type_)
        topics.insert(d_.TopicName(e.topic));
    }
    for (const std::string& t : topics) std::printf("%s\n", t.c_str());
    return 0;
  }

 private:
  Discovering d_;
  std::string type_;
};

}  // namespace

std::unique_ptr<Verb> MakeInfo() { return std::make_unique<Info>(); }
std::unique_ptr<Verb> MakeType() { return std::make_unique<Type>(); }
std::unique_ptr<Verb> MakeFind() { return std::make_unique<Find>(); }

}  // namespace rdh::nodes::topic
