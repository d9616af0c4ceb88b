// `rdh_topic interface list / show TYPE`: the project's message definitions, compiled in, like
// `ros2 interface`.
#include <cstdio>

#include "nodes/inspect/interfaces.h"
#include "nodes/tools/topic/verb.h"

namespace rdh::nodes::topic {
namespace {

class Interface : public Verb {
 public:
  CLI::App* Add(CLI::App& app) override {
    CLI::App* c = app.add_subcommand(
        "interface", "the project's message definitions (.msg), like `ros2 interface`");
    c->require_subcommand(1);
    list_ = c->add_subcommand("list", "every message type of rdhnet_msgs");
    CLI::App* show = c->add_subcommand(
        "show", "a message's definition, nested messages indented under their field");
    show->add_option(
            "type", type_,
            "Observation, rdhnet_msgs/msg/Observation or rdhnet_msgs::msg::dds_::Observation_")
        ->required();
    return c;
  }

  bool UsesDds() const override { return false; }

  int Run(dds::Participant*) override {
    if (*list_) {
      for (const auto& [name, text] : inspect::Interfaces())
        std::printf("rdhnet_msgs/msg/%s\n", name.c_str());
    } else {
      std::printf("%s", inspect::ShowInterface(type_).c_str());
    }
    return 0;
  }

 private:
  CLI::App* list_ = nullptr;
  std::string type_;
};

}  // namespace

std::unique_ptr<Verb> MakeInterface() { return std::make_unique<Interface>(); }

}  // namespace rdh::nodes::topic
