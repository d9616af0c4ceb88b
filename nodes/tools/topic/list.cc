// `rdh_topic list`: every topic in the domain (-t: with its type; from discovery: any vendor's).
#include <cstdio>
#include <map>
#include <set>

#include "nodes/tools/topic/verb.h"

namespace rdh::nodes::topic {
namespace {

class List : public Verb {
 public:
  CLI::App* Add(CLI::App& app) override {
    CLI::App* c = app.add_subcommand("list", "every topic in the domain");
    c->add_flag("-t,--show-types", types_, "each topic's type");
    c->add_flag("-v,--verbose", verbose_, "types, publisher and subscriber counts");
    AddDiscovering(c, d_);
    return c;
  }

  int Run(dds::Participant* p) override {
    struct Topic {
      std::set<std::string> types;
      int publishers = 0, subscribers = 0;
    };
    std::map<std::string, Topic> topics;
    for (const inspect::Endpoint& e : inspect::Discover(*p, d_.wait).endpoints) {
      Topic& t = topics[e.topic];
      t.types.insert(e.type);
      ++(e.writer ? t.publishers : t.subscribers);
    }
    for (const auto& [name, t] : topics) {
      std::string line = d_.TopicName(name);
      if (types_ || verbose_) {
        std::string types;
        for (const std::string& ty : t.types)
          types += (types.empty() ? "" : ", ") + d_.TypeName(ty);
        line += " [" + types + "]";
      }
      if (verbose_) {
        line += " " + std::to_string(t.publishers) + " publisher(s), " +
                std::to_string(t.subscribers) + " subscriber(s)";
      }
      std::printf("%s\n", line.c_str());
    }
    return 0;
  }

 private:
  Discovering d_;
  bool types_ = false, verbose_ = false;
};

}  // namespace

std::unique_ptr<Verb> MakeList() { return std::make_unique<List>(); }

}  // namespace rdh::nodes::topic
