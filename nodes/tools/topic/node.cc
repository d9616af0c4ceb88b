// `rdh_topic node list`: every node of the domain, like `ros2 node list`; `node info NAME`: its
// host, process, publishers and subscribers.
#include <algorithm>
#include <cstdio>
#include <set>
#include <tuple>

#include "nodes/base/input_error.h"
#include "nodes/tools/topic/verb.h"

namespace rdh::nodes::topic {
namespace {

using inspect::Endpoint;
using inspect::Node;

class NodeVerbs : public Verb {
 public:
  CLI::App* Add(CLI::App& app) override {
    CLI::App* c = app.add_subcommand(
        "node", "the domain's participants, like `ros2 node` (each process's, named by its role)");
    c->require_subcommand(1);
    list_ = c->add_subcommand("list", "every participant by name (/sim, /agent_0)");
    list_->add_flag("-v,--verbose", verbose_, "each one's host, process, pid and endpoint counts");
    info_ = c->add_subcommand("info", "a participant's host, process, publishers and subscribers");
    info_->add_option("name", name_, "/agent_0 (or agent_0)")->required();
    for (CLI::App* s : {list_, info_}) AddDiscovering(s, d_);
    return c;
  }

  int Run(dds::Participant* p) override { return *list_ ? List(*p) : Info(*p); }

 private:
  // Every node by name with its namespace (/rdh/sim, /rdh/lab/agent_0), sorted; -v adds where it
  // runs and its endpoint counts.
  int List(dds::Participant& p) const {
    const inspect::Discovery d = inspect::Discover(p, d_.wait);
    std::vector<const Node*> nodes;
    for (const Node& n : d.nodes) nodes.push_back(&n);
    std::sort(nodes.begin(), nodes.end(), [](const Node* a, const Node* b) {
      return std::tuple(a->FullName(), a->host, a->pid) <
             std::tuple(b->FullName(), b->host, b->pid);
    });
    for (const Node* n : nodes) {
      std::string line = n->FullName();
      if (verbose_) {
        int pubs = 0, subs = 0;
        for (const Endpoint& e : d.endpoints) {
          if (n->Owns(e)) ++(e.writer ? pubs : subs);
        }
        line += "  host " + n->host + ", " + n->process + " (pid " + n->pid + "), " +
                std::to_string(pubs) + " publisher(s), " + std::to_string(subs) + " subscriber(s)";
      }
      std::printf("%s\n", line.c_str());
    }
    return 0;
  }

  // For each node of that name, where it runs and its publishers and subscribers (topic: type),
  // sorted. "/lab/agent_0" names one node; a bare "agent_0" (or "/agent_0") also matches it in
  // any namespace.
  int Info(dds::Participant& p) const {
    const std::string name = name_.rfind('/', 0) == 0 ? name_ : "/" + name_;
    const inspect::Discovery d = inspect::Discover(p, d_.wait);
    int shown = 0;
    for (const Node& n : d.nodes) {
      if (n.FullName() != name && "/" + n.name != name) continue;
      std::printf("%s%s\n  Host: %s\n  Process: %s (pid %s)\n", shown++ ? "\n" : "",
                  n.FullName().c_str(), n.host.c_str(), n.process.c_str(), n.pid.c_str());
      for (bool writer : {false, true}) {
        std::set<std::string> lines;
        for (const Endpoint& e : d.endpoints) {
          if (n.Owns(e) && e.writer == writer)
            lines.insert(d_.TopicName(e.topic) + ": " + d_.TypeName(e.type));
        }
        std::printf("  %s:\n", writer ? "Publishers" : "Subscribers");
        for (const std::string& l : lines) std::printf("    %s\n", l.c_str());
      }
    }
    if (shown == 0) {
      throw InputError("node '" + name + "' not found in the domain " +
                       inspect::AfterWait(d_.wait) + "; see `rdh_topic node list`");
    }
    return 0;
  }

  Discovering d_;
  CLI::App *list_ = nullptr, *info_ = nullptr;
  bool verbose_ = false;
  std::string name_;
};

}  // namespace

std::unique_ptr<Verb> MakeNode() { return std::make_unique<NodeVerbs>(); }

}  // namespace rdh::nodes::topic
