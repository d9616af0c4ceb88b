// rdh_topic: inspect a DDS domain the way `ros2 topic` does, with no ROS 2 installation.
//   list            every topic in the domain (-t: with its type; from discovery: any vendor's)
//   info TOPIC      its type, and each publisher / subscriber with participant and QoS
//   echo TOPIC      print samples of the project's types readably
//   hz TOPIC        the publishing rate (from the samples' source timestamps)
//   bw TOPIC        the bandwidth (serialized bytes per second)
//   pub TOPIC VALUES  publish an observation or an action written as YAML, like `ros2 topic pub`
//   node list       every participant (a node of the project is one), like `ros2 node list`
//   node info NAME  a participant's host, process, publishers and subscribers
// TOPIC is a DDS name (rt/agent_0/observation) or a ROS 2 one (/agent_0/observation); --ros2
// prints ROS 2 names and types (rdhnet_msgs/msg/Observation).
#include <dds/ddsi/ddsi_serdata.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <deque>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "nodes/base/input_error.h"
#include "nodes/base/main_guard.h"
#include "nodes/base/process.h"
#include "nodes/base/stats.h"
#include "nodes/dds/dds.h"

namespace rdh::nodes {
namespace {

// ---- discovery ---------------------------------------------------------------------------------

struct Endpoint {
  bool writer = false;
  std::string topic, type, participant;
  std::string participant_key;  // GuidKey of its participant
  std::string reliability, durability, history, liveliness, deadline;
  bool transient_local = false, reliable = false;
};

std::string DurationText(dds_duration_t d) {
  if (d == DDS_INFINITY) return "infinite";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f s", static_cast<double>(d) / 1e9);
  return buf;
}

// DDS names to ROS 2's and back: rt/a/b <-> /a/b, rdhnet_msgs::msg::dds_::T_ <-> rdhnet_msgs/msg/T.
std::string Ros2TopicName(const std::string& dds) {
  return dds.rfind("rt/", 0) == 0 ? dds.substr(2) : dds;
}
std::string DdsTopicName(const std::string& name) {
  if (name.rfind("rt/", 0) == 0) return name;
  return "rt/" + (name.rfind('/', 0) == 0 ? name.substr(1) : name);
}
std::string Ros2TypeName(const std::string& dds) {
  const std::string mid = "::msg::dds_::";
  const size_t at = dds.find(mid);
  if (at == std::string::npos || dds.empty() || dds.back() != '_') return dds;
  return dds.substr(0, at) + "/msg/" +
         dds.substr(at + mid.size(), dds.size() - at - mid.size() - 1);
}

std::string GuidKey(const dds_guid_t& g) {
  return std::string(reinterpret_cast<const char*>(g.v), 16);
}

// A participant as discovery shows it: its entity name and what Cyclone adds to its QoS
// properties about where it runs (other vendors may leave them out: "?").
struct Node {
  std::string key, name, host = "?", process = "?", pid = "?";
  std::string ns;  // "/lab" when it publishes rt/lab/<name>/status (every node of the project)
  std::string FullName() const { return ns + "/" + name; }
};

std::string PropertyOr(const dds_qos_t* q, const char* name, const std::string& fallback) {
  char* value = nullptr;
  std::string out = fallback;
  if (q && dds_qget_prop(q, name, &value) && value) out = value;
  dds_free(value);
  return out;
}

struct Discovery {
  std::vector<Node> nodes;  // in discovery order
  std::vector<Endpoint> endpoints;
};

// The namespace a node's own status topic is under: rt/<ns>/<name>/status -> "/<ns>".
void SetNamespaces(Discovery& d) {
  for (Node& n : d.nodes) {
    const std::string tail = "/" + n.name + "/status";
    for (const Endpoint& e : d.endpoints) {
      if (e.participant_key != n.key || !e.writer || e.topic.rfind("rt/", 0) != 0 ||
          e.topic.size() < tail.size() + 2 ||
          e.topic.compare(e.topic.size() - tail.size(), tail.size(), tail) != 0) {
        continue;
      }
      n.ns = e.topic.substr(2, e.topic.size() - tail.size() - 2);  // "/lab", or "" for rt/<name>
      break;
    }
  }
}

std::string QosText(const dds_qos_t* q, Endpoint& e) {
  dds_reliability_kind_t rel;
  dds_duration_t blocking;
  if (dds_qget_reliability(q, &rel, &blocking)) {
    e.reliable = rel == DDS_RELIABILITY_RELIABLE;
    e.reliability = e.reliable ? "reliable" : "best_effort";
  }
  dds_durability_kind_t dur;
  if (dds_qget_durability(q, &dur)) {
    e.transient_local = dur == DDS_DURABILITY_TRANSIENT_LOCAL;
    e.durability = dur == DDS_DURABILITY_VOLATILE ? "volatile"
                   : e.transient_local            ? "transient_local"
                                                  : "transient/persistent";
  }
  dds_history_kind_t hist;
  int32_t depth;
  if (dds_qget_history(q, &hist, &depth)) {
    e.history = hist == DDS_HISTORY_KEEP_ALL ? "keep_all" : "keep_last " + std::to_string(depth);
  }
  dds_liveliness_kind_t live = DDS_LIVELINESS_AUTOMATIC;
  dds_duration_t lease = DDS_INFINITY;
  dds_qget_liveliness(q, &live, &lease);  // absent: the defaults, automatic and infinite
  e.liveliness =
      std::string(live == DDS_LIVELINESS_AUTOMATIC               ? "automatic"
                  : live == DDS_LIVELINESS_MANUAL_BY_PARTICIPANT ? "manual_by_participant"
                                                                 : "manual_by_topic") +
      ", lease " + DurationText(lease);
  dds_duration_t deadline = DDS_INFINITY;
  dds_qget_deadline(q, &deadline);
  e.deadline = DurationText(deadline);
  return e.reliability + ", " + e.durability + ", " + e.history;
}

// What the built-in topic readers hold now (other than this tool's own participant).
Discovery Discovered(const dds_guid_t& self, dds_entity_t parts, dds_entity_t pubs,
                     dds_entity_t subs) {
  constexpr int kMax = 4096;
  std::vector<void*> buf(kMax, nullptr);
  std::vector<dds_sample_info_t> info(kMax);
  Discovery out;
  std::map<std::string, std::string> names;    // participant guid -> name
  std::fill(buf.begin(), buf.end(), nullptr);  // loaned buffers
  dds_return_t n =
      dds::Check(dds_read(parts, buf.data(), info.data(), kMax, kMax), "read participants");
  for (int i = 0; i < n; ++i) {
    if (!info[i].valid_data || info[i].instance_state != DDS_IST_ALIVE) continue;
    const auto* s = static_cast<const dds_builtintopic_participant_t*>(buf[i]);
    char* name = nullptr;
    Node node;
    node.key = GuidKey(s->key);
    node.name = s->qos && dds_qget_entity_name(s->qos, &name) && name ? name : "?";
    dds_free(name);
    node.host = PropertyOr(s->qos, "__Hostname", node.host);
    node.process = PropertyOr(s->qos, "__ProcessName", node.process);
    node.pid = PropertyOr(s->qos, "__Pid", node.pid);
    names[node.key] = node.name;
    if (node.key != GuidKey(self)) out.nodes.push_back(node);
  }
  dds_return_loan(parts, buf.data(), n);
  for (const auto& [reader, writer] : {std::pair{pubs, true}, std::pair{subs, false}}) {
    std::fill(buf.begin(), buf.end(), nullptr);
    n = dds::Check(dds_read(reader, buf.data(), info.data(), kMax, kMax), "read endpoints");
    for (int i = 0; i < n; ++i) {
      if (!info[i].valid_data || info[i].instance_state != DDS_IST_ALIVE) continue;
      const auto* s = static_cast<const dds_builtintopic_endpoint_t*>(buf[i]);
      if (GuidKey(s->participant_key) == GuidKey(self)) continue;
      Endpoint e;
      e.writer = writer;
      e.topic = s->topic_name ? s->topic_name : "";
      e.type = s->type_name ? s->type_name : "";
      e.participant_key = GuidKey(s->participant_key);
      const auto it = names.find(e.participant_key);
      e.participant = it != names.end() ? it->second : "?";
      if (s->qos) QosText(s->qos, e);
      out.endpoints.push_back(e);
    }
    dds_return_loan(reader, buf.data(), n);
  }
  SetNamespaces(out);
  return out;
}

// Everything discovered within `wait` seconds (other than this tool's own participant); with
// `enough`, as soon as the endpoints discovered satisfy it.
Discovery Discover(dds::Participant& p, double wait,
                   const std::function<bool(const std::vector<Endpoint>&)>& enough = {}) {
  dds_guid_t self;
  dds::Check(dds_get_guid(p.handle(), &self), "own guid");
  const dds_entity_t parts =
      dds::Check(dds_create_reader(p.handle(), DDS_BUILTIN_TOPIC_DCPSPARTICIPANT, nullptr, nullptr),
                 "participant reader");
  const dds_entity_t pubs =
      dds::Check(dds_create_reader(p.handle(), DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr),
                 "publication reader");
  const dds_entity_t subs = dds::Check(
      dds_create_reader(p.handle(), DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION, nullptr, nullptr),
      "subscription reader");
  const double start = MonotonicSeconds();
  Discovery out;
  while (true) {
    const double left = wait - (MonotonicSeconds() - start);
    std::this_thread::sleep_for(
        std::chrono::duration<double>(std::clamp(enough ? std::min(left, 0.1) : left, 0.0, wait)));
    out = Discovered(self, parts, pubs, subs);
    if ((enough && enough(out.endpoints)) || MonotonicSeconds() - start >= wait ||
        StopRequested()) {
      break;
    }
  }
  dds_delete(parts);
  dds_delete(pubs);
  dds_delete(subs);
  return out;
}

// ---- printing the project's types
// ----------------------------------------------------------------

struct Printer {
  std::ostringstream out;
  bool full = false;
  template <typename T>
  void Seq(const char* name, const T* data, uint32_t n) {
    out << name << ": [";
    const uint32_t shown = full ? n : std::min<uint32_t>(n, 8);
    for (uint32_t i = 0; i < shown; ++i) out << (i ? ", " : "") << +data[i];
    if (shown < n) out << ", ... (" << n << " values)";
    out << "]\n";
  }
  template <typename S>
  void Seq(const char* name, const S& s) {
    Seq(name, s._buffer, s._length);
  }
  template <typename T>
  void Field(const char* name, const T& v) {
    out << name << ": " << +v << "\n";
  }
  void Field(const char* name, bool v) { out << name << ": " << (v ? "true" : "false") << "\n"; }
  void Field(const char* name, const char* v) { out << name << ": '" << (v ? v : "") << "'\n"; }
};

void Print(Printer& p, const msg::WorldState& m) {
  p.Field("episode", m.episode);
  p.Field("step", m.step);
  p.Field("test", m.test);
  p.Field("reward", m.reward);
  p.Field("episode_return", m.episode_return);
  p.out << "entities:\n";
  for (uint32_t i = 0; i < m.entities._length; ++i) {
    const msg::Entity& e = m.entities._buffer[i];
    p.out << "- {kind: " << +e.kind << ", x: " << e.x << ", y: " << e.y << ", vx: " << e.vx
          << ", vy: " << e.vy << ", radius: " << e.radius << "}\n";
  }
}
void Print(Printer& p, const msg::Observation& m) {
  p.Field("episode", m.episode);
  p.Field("step", m.step);
  p.Field("test", m.test);
  p.Field("agent", m.agent);
  p.Seq("own_velocity", m.own_velocity, 2);
  p.Seq("own_position", m.own_position);
  p.out << "others:\n";
  for (uint32_t i = 0; i < m.others._length; ++i) {
    const msg::ObservedEntity& e = m.others._buffer[i];
    p.out << "- {kind: " << +e.kind << ", x: " << e.x << ", y: " << e.y << ", vx: " << e.vx
          << ", vy: " << e.vy << "}\n";
  }
  p.Seq("flat", m.flat);
}
void Print(Printer& p, const msg::Action& m) {
  p.Field("agent", m.agent);
  p.Field("episode", m.episode);
  p.Field("step", m.step);
  p.Field("policy_version", m.policy_version);
  p.Seq("force", m.force, 2);
}
void Print(Printer& p, const msg::Transition& m) {
  p.Field("episode", m.episode);
  p.Field("step", m.step);
  p.Field("last", m.last);
  p.Seq("state", m.state);
  p.Seq("entity_pos", m.entity_pos);
  p.Seq("entity_vel", m.entity_vel);
  p.Seq("own_vel", m.own_vel);
  p.Seq("own_pos", m.own_pos);
  p.Seq("flat", m.flat);
  p.Seq("actions", m.actions);
  p.Field("reward", m.reward);
  p.Field("terminal", m.terminal);
  p.Seq("versions", m.versions);
  p.Seq("missed", m.missed);
}
void Print(Printer& p, const msg::PolicyWeights& m) {
  p.Field("version", m.version);
  p.Field("architecture", m.architecture);
  p.Field("chunk", m.chunk);
  p.Field("num_chunks", m.num_chunks);
  p.Field("total_size", m.total_size);
  p.Seq("data", m.data);
}
void Print(Printer& p, const msg::NodeStatus& m) {
  p.Field("node", m.node);
  p.Field("state", m.state);
  p.Field("policy_version", m.policy_version);
  p.Field("episode", m.episode);
  p.Field("env_steps", m.env_steps);
  p.Field("received", m.received);
  p.Field("rejected", m.rejected);
  p.Field("missed", m.missed);
  p.Field("write_failures", m.write_failures);
  p.Field("gradient_steps", m.gradient_steps);
  p.Field("uptime", m.uptime);
}
void Print(Printer& p, const msg::EpisodeSummary& m) {
  p.Field("episode", m.episode);
  p.Field("test", m.test);
  p.Field("episode_return", m.episode_return);
  p.Field("env_steps", m.env_steps);
  p.Field("missed_actions", m.missed_actions);
}
void Print(Printer& p, const msg::Evaluation& m) {
  p.Field("env_steps", m.env_steps);
  p.Field("episodes", m.episodes);
  p.Field("mean", m.mean);
  p.Field("std", m.std);
  p.Seq("returns", m.returns);
}

struct KnownType {
  const dds_topic_descriptor_t* descriptor;
  std::function<std::string(const void*, bool)> print;
};

template <typename T>
KnownType Known() {
  return {dds::MsgType<T>::descriptor(), [](const void* sample, bool full) {
            Printer p;
            p.full = full;
            Print(p, *static_cast<const T*>(sample));
            return p.out.str();
          }};
}

const std::map<std::string, KnownType>& KnownTypes() {
  static const std::map<std::string, KnownType> types = [] {
    std::map<std::string, KnownType> m;
    auto add = [&m](KnownType k) { m.emplace(k.descriptor->m_typename, k); };
    add(Known<msg::WorldState>());
    add(Known<msg::Observation>());
    add(Known<msg::Action>());
    add(Known<msg::Transition>());
    add(Known<msg::PolicyWeights>());
    add(Known<msg::NodeStatus>());
    add(Known<msg::EpisodeSummary>());
    add(Known<msg::Evaluation>());
    return m;
  }();
  return types;
}

// ---- commands ----------------------------------------------------------------------------------

struct Options {
  std::string topic;
  std::string values;       // pub: the sample as YAML
  double rate = 1.0;        // [Hz] pub: how often (0 with --once: one sample)
  std::string node;         // node info: the participant's name (/agent_0 or agent_0)
  double wait = 1.5;        // [s] discovery time
  double duration = 0;      // [s] hz/bw/echo: stop after this long (0 = until Ctrl-C)
  int count = 0;            // echo: stop after this many samples (0 = unlimited)
  int window = 10000;       // hz: samples in the rate window
  bool full = false;        // echo: every value of long sequences
  bool verbose = false;     // list, node list: endpoint counts; info: every QoS policy
  bool types = false;       // list: each topic's type
  bool ros2 = false;        // print ROS 2 names and types
  std::string field;        // echo: only this top-level field
  std::string reliability;  // echo/hz/bw: reliable | best_effort (default: what the writers offer)
  std::string TopicName(const std::string& dds) const { return ros2 ? Ros2TopicName(dds) : dds; }
  std::string TypeName(const std::string& dds) const { return ros2 ? Ros2TypeName(dds) : dds; }
};

int List(dds::Participant& p, const Options& o) {
  std::map<std::string, std::pair<std::set<std::string>, std::pair<int, int>>> topics;
  for (const Endpoint& e : Discover(p, o.wait).endpoints) {
    auto& t = topics[e.topic];
    t.first.insert(e.type);
    (e.writer ? t.second.first : t.second.second)++;
  }
  for (const auto& [name, t] : topics) {
    std::string line = o.TopicName(name);
    if (o.types || o.verbose) {
      std::string types;
      for (const auto& ty : t.first) types += (types.empty() ? "" : ", ") + o.TypeName(ty);
      line += " [" + types + "]";
    }
    if (o.verbose) {
      line += " " + std::to_string(t.second.first) + " publisher(s), " +
              std::to_string(t.second.second) + " subscriber(s)";
    }
    std::printf("%s\n", line.c_str());
  }
  return 0;
}

int Info(dds::Participant& p, const Options& o) {
  std::vector<Endpoint> found;
  for (const Endpoint& e : Discover(p, o.wait).endpoints) {
    if (e.topic == o.topic) found.push_back(e);
  }
  if (found.empty()) {
    std::fprintf(stderr, "topic '%s' not found in the domain (after %.1f s)\n", o.topic.c_str(),
                 o.wait);
    return 1;
  }
  std::printf("Topic: %s\nType: %s\n", o.TopicName(o.topic).c_str(),
              o.TypeName(found[0].type).c_str());
  for (bool writer : {true, false}) {
    const auto count = std::count_if(found.begin(), found.end(),
                                     [&](const Endpoint& e) { return e.writer == writer; });
    std::printf("%s count: %ld\n", writer ? "Publisher" : "Subscription", static_cast<long>(count));
    for (const Endpoint& e : found) {
      if (e.writer != writer) continue;
      std::printf("  participant: %s\n", e.participant.c_str());
      if (o.verbose) {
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

// `ros2 node list`: every participant by name with its run's namespace (/sim, /lab/agent_0),
// sorted; -v adds where it runs and its endpoint counts.
int NodeList(dds::Participant& p, const Options& o) {
  const Discovery d = Discover(p, o.wait);
  std::vector<const Node*> nodes;
  for (const Node& n : d.nodes) nodes.push_back(&n);
  std::sort(nodes.begin(), nodes.end(), [](const Node* a, const Node* b) {
    return std::tuple(a->FullName(), a->host, a->pid) < std::tuple(b->FullName(), b->host, b->pid);
  });
  for (const Node* n : nodes) {
    std::string line = n->FullName();
    if (o.verbose) {
      int pubs = 0, subs = 0;
      for (const Endpoint& e : d.endpoints) {
        if (e.participant_key == n->key) ++(e.writer ? pubs : subs);
      }
      line += "  host " + n->host + ", " + n->process + " (pid " + n->pid + "), " +
              std::to_string(pubs) + " publisher(s), " + std::to_string(subs) + " subscriber(s)";
    }
    std::printf("%s\n", line.c_str());
  }
  return 0;
}

// `ros2 node info`: for each participant of that name, where it runs and its publishers and
// subscribers (topic: type), sorted.
int NodeInfo(dds::Participant& p, const Options& o) {
  // "/lab/agent_0" names one node; a bare "agent_0" (or "/agent_0") also matches it in any
  // namespace.
  const std::string name = o.node.rfind('/', 0) == 0 ? o.node : "/" + o.node;
  const Discovery d = Discover(p, o.wait);
  int shown = 0;
  for (const Node& n : d.nodes) {
    if (n.FullName() != name && "/" + n.name != name) continue;
    std::printf("%s%s\n  Host: %s\n  Process: %s (pid %s)\n", shown++ ? "\n" : "",
                n.FullName().c_str(), n.host.c_str(), n.process.c_str(), n.pid.c_str());
    for (bool writer : {false, true}) {
      std::set<std::string> lines;
      for (const Endpoint& e : d.endpoints) {
        if (e.participant_key == n.key && e.writer == writer) {
          lines.insert(o.TopicName(e.topic) + ": " + o.TypeName(e.type));
        }
      }
      std::printf("  %s:\n", writer ? "Publishers" : "Subscribers");
      for (const std::string& l : lines) std::printf("    %s\n", l.c_str());
    }
  }
  if (shown == 0) {
    std::fprintf(stderr,
                 "node '%s' not found in the domain (after %.1f s); see `rdh_topic node list`\n",
                 name.c_str(), o.wait);
    return 1;
  }
  return 0;
}

// ---- publishing (pub) --------------------------------------------------------------------------

// The fields of one YAML mapping, read by name; Done() refuses any it did not read.
class Fields {
 public:
  Fields(const YAML::Node& node, std::string what) : node_(node), what_(std::move(what)) {
    if (!node.IsMap()) throw InputError(what_ + ": expected a mapping such as {step: 3, ...}");
  }
  template <typename T>
  T Get(const std::string& key, T fallback) {
    used_.insert(key);
    const YAML::Node v = node_[key];
    if (!v) return fallback;
    try {
      return v.as<T>();
    } catch (const YAML::Exception&) {
      throw InputError(what_ + "." + key + ": cannot read '" + YAML::Dump(v) + "' as " + Kind<T>());
    }
  }
  std::vector<float> Floats(const std::string& key, int exact = -1) {
    const auto out = Get<std::vector<float>>(key, {});
    if (exact >= 0 && node_[key] && static_cast<int>(out.size()) != exact) {
      throw InputError(what_ + "." + key + ": expected " + std::to_string(exact) +
                       " numbers, got " + std::to_string(out.size()));
    }
    return out;
  }
  YAML::Node Node(const std::string& key) {
    used_.insert(key);
    return node_[key];
  }
  void Done() const {
    for (const auto& kv : node_) {
      const std::string key = kv.first.as<std::string>();
      if (!used_.count(key)) {
        std::string known;
        for (const std::string& k : used_) known += (known.empty() ? "" : ", ") + k;
        throw InputError(what_ + ": unknown field '" + key + "' (fields: " + known + ")");
      }
    }
  }

 private:
  template <typename T>
  static std::string Kind() {
    if constexpr (std::is_same_v<T, bool>) return "true or false";
    if constexpr (std::is_floating_point_v<T>) return "a number";
    if constexpr (std::is_integral_v<T>) return "a non-negative integer";
    return "a list of numbers";
  }
  YAML::Node node_;
  std::string what_;
  std::set<std::string> used_;
};

// An observation from YAML, with the storage its sequences borrow once bound.
struct ObservationSample {
  msg::Observation m{};
  std::vector<float> position, flat;
  std::vector<msg::ObservedEntity> others;
  const msg::Observation& Bind() {
    dds::Borrow(m.own_position, position);
    dds::Borrow(m.flat, flat);
    dds::Borrow(m.others, others);
    return m;
  }
};
ObservationSample ParseObservation(const YAML::Node& node) {
  Fields f(node, "Observation");
  ObservationSample s;
  s.m.episode = f.Get<uint32_t>("episode", 0);
  s.m.step = f.Get<uint32_t>("step", 0);
  s.m.test = f.Get<bool>("test", false);
  s.m.agent = f.Get<uint32_t>("agent", 0);
  const std::vector<float> vel = f.Floats("own_velocity", 2);
  if (!vel.empty()) std::copy(vel.begin(), vel.end(), s.m.own_velocity);
  s.position = f.Floats("own_position");
  s.flat = f.Floats("flat");
  const YAML::Node others = f.Node("others");
  if (others && !others.IsSequence()) {
    throw InputError("Observation.others: expected a list of {kind, x, y, vx, vy}");
  }
  for (size_t i = 0; others && i < others.size(); ++i) {
    Fields e(others[i], "Observation.others[" + std::to_string(i) + "]");
    msg::ObservedEntity x{};
    x.kind = static_cast<uint8_t>(e.Get<unsigned>("kind", 0));
    x.x = e.Get<float>("x", 0), x.y = e.Get<float>("y", 0);
    x.vx = e.Get<float>("vx", 0), x.vy = e.Get<float>("vy", 0);
    e.Done();
    s.others.push_back(x);
  }
  f.Done();
  return s;
}
msg::Action ParseAction(const YAML::Node& node) {
  Fields f(node, "Action");
  msg::Action m{};
  m.agent = f.Get<uint32_t>("agent", 0);
  m.episode = f.Get<uint32_t>("episode", 0);
  m.step = f.Get<uint32_t>("step", 0);
  m.policy_version = f.Get<uint64_t>("policy_version", 0);
  const std::vector<float> force = f.Floats("force", 2);
  if (!force.empty()) std::copy(force.begin(), force.end(), m.force);
  f.Done();
  return m;
}

// Writes `sample` on `topic` with the project's QoS for it, once (after a reader matched, and
// until it acknowledged) or at `rate` until stopped.
template <typename T>
int Publish(dds::Participant& p, const Options& o, const T& sample) {
  const dds::Writer<T> writer(p, o.topic, dds::Profile::kLockstep);
  const double start = MonotonicSeconds();
  while (writer.Matched() == 0 && MonotonicSeconds() - start < o.wait && !StopRequested()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (writer.Matched() == 0) {
    std::fprintf(stderr, "pub: no subscriber of %s matched in %.1f s; publishing anyway\n",
                 o.topic.c_str(), o.wait);
  }
  for (int sent = 0; !StopRequested();) {
    writer.Write(sample);
    std::printf("publishing #%d: %s\n", ++sent, o.values.c_str());
    std::fflush(stdout);
    if (o.count > 0 && sent >= o.count) break;
    const double next = start + sent / o.rate;
    while (MonotonicSeconds() < next && !StopRequested()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  dds_wait_for_acks(writer.handle(), DDS_SECS(2));  // a reliable reader has it before we leave
  return 0;
}

// What `pub` writes, parsed (and refused) before any DDS entity exists.
struct PubSample {
  std::optional<ObservationSample> observation;
  std::optional<msg::Action> action;
};

PubSample ParsePub(const Options& o) {
  YAML::Node node;
  try {
    node = YAML::Load(o.values);
  } catch (const YAML::Exception& e) {
    throw InputError("pub: VALUES is not YAML ('" + o.values + "'): " + e.msg);
  }
  const auto ends = [&](const std::string& tail) {
    return o.topic.size() > tail.size() &&
           o.topic.compare(o.topic.size() - tail.size(), tail.size(), tail) == 0;
  };
  PubSample out;
  if (ends("/observation")) {
    out.observation = ParseObservation(node);
  } else if (ends("/action")) {
    out.action = ParseAction(node);
  } else {
    throw InputError("pub: " + o.topic +
                     ": pub writes agents' observations (rt/agent_<i>/observation) and actions "
                     "(rt/agent_<i>/action)");
  }
  return out;
}

int Pub(dds::Participant& p, const Options& o, PubSample& sample) {
  if (sample.observation) return Publish(p, o, sample.observation->Bind());
  return Publish(p, o, *sample.action);
}

// A reader on `topic` whose QoS matches what its writers offer (transient-local when they all
// are, so `echo` of a latched topic shows its last sample).
dds_entity_t SubscribeTo(dds::Participant& p, const Options& o, const KnownType** known) {
  std::vector<Endpoint> writers;
  const auto has_writer = [&o](const std::vector<Endpoint>& all) {
    return std::any_of(all.begin(), all.end(),
                       [&o](const Endpoint& e) { return e.topic == o.topic && e.writer; });
  };
  for (const Endpoint& e : Discover(p, o.wait, has_writer).endpoints) {
    if (e.topic == o.topic && e.writer) writers.push_back(e);
  }
  if (writers.empty()) {
    throw std::runtime_error("topic '" + o.topic + "' has no publisher in the domain (after " +
                             std::to_string(o.wait) + " s); see `rdh_topic list`");
  }
  const auto it = KnownTypes().find(writers[0].type);
  if (it == KnownTypes().end()) {
    throw std::runtime_error(
        "topic '" + o.topic + "' has type " + writers[0].type +
        ", which is not one of rdhnet's (echo, hz and bw read rdhnet_msgs types)");
  }
  *known = &it->second;
  const bool latched = std::all_of(writers.begin(), writers.end(), [](const Endpoint& e) {
    return e.transient_local && e.reliable;
  });
  const bool reliable = o.reliability.empty() ? latched : o.reliability == "reliable";
  dds_qos_t* q = dds_create_qos();
  if (reliable) {
    dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  } else {
    dds_qset_reliability(q, DDS_RELIABILITY_BEST_EFFORT, 0);
  }
  // Transient-local (the last sample of a latched topic) needs a reliable reader.
  if (latched && reliable) dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_liveliness(q, DDS_LIVELINESS_AUTOMATIC, DDS_INFINITY);
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 1000);
  const dds_entity_t reader =
      dds::Check(dds_create_reader(p.handle(), p.Topic(it->second.descriptor, o.topic), q, nullptr),
                 "reader on " + o.topic);
  dds_delete_qos(q);
  return reader;
}

bool TimeUp(const Options& o, double start) {
  return StopRequested() || (o.duration > 0 && MonotonicSeconds() - start >= o.duration);
}

// The lines of one top-level field of a printed sample ("name: value", or "name:" and its "- "
// items).
std::string FieldOf(const std::string& text, const std::string& field) {
  std::istringstream in(text);
  std::string line, out;
  bool inside = false;
  while (std::getline(in, line)) {
    const bool item = line.rfind("- ", 0) == 0;
    if (!item) inside = line.rfind(field + ":", 0) == 0;
    if (inside) out += line + "\n";
  }
  return out;
}

int Echo(dds::Participant& p, const Options& o) {
  const KnownType* known = nullptr;
  const dds_entity_t reader = SubscribeTo(p, o, &known);
  const double start = MonotonicSeconds();
  int shown = 0;
  void* buf[64] = {};
  dds_sample_info_t info[64];
  while (!TimeUp(o, start) && (o.count == 0 || shown < o.count)) {
    std::fill(std::begin(buf), std::end(buf), nullptr);  // loaned buffers
    const dds_return_t n = dds::Check(dds_take(reader, buf, info, 64, 64), "take");
    for (int i = 0; i < n && (o.count == 0 || shown < o.count); ++i) {
      if (!info[i].valid_data) continue;
      const std::string text = known->print(buf[i], o.full);
      std::printf("%s---\n", o.field.empty() ? text.c_str() : FieldOf(text, o.field).c_str());
      ++shown;
    }
    if (n > 0) dds_return_loan(reader, buf, n);
    std::fflush(stdout);
    if (n == 0) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return 0;
}

// hz and bw: arrival times and serialized sizes of every sample.
int Rate(dds::Participant& p, const Options& o, bool bandwidth) {
  const KnownType* known = nullptr;
  const dds_entity_t reader = SubscribeTo(p, o, &known);
  // (source timestamp [s], bytes): the writer's clock, so a batch taken at once keeps its spacing.
  std::deque<std::pair<double, uint32_t>> window;
  const double start = MonotonicSeconds();
  double last_print = start;
  uint64_t taken = 0, taken_at_print = 0;
  ddsi_serdata* buf[64];
  dds_sample_info_t info[64];
  while (!TimeUp(o, start)) {
    const dds_return_t n = dds::Check(dds_takecdr(reader, buf, 64, info, 0), "take");
    const double now = MonotonicSeconds();
    for (int i = 0; i < n; ++i) {
      if (info[i].valid_data) {
        window.emplace_back(static_cast<double>(info[i].source_timestamp) / 1e9,
                            ddsi_serdata_size(buf[i]));
        if (static_cast<int>(window.size()) > o.window) window.pop_front();
        ++taken;
      }
      ddsi_serdata_unref(buf[i]);
    }
    // Several writers' samples may interleave out of time order: keep the window sorted.
    if (n > 0 && !std::is_sorted(window.begin(), window.end()))
      std::sort(window.begin(), window.end());
    if (now - last_print >= 1.0) {
      last_print = now;
      const bool fresh = taken > taken_at_print;  // a publisher that stopped shows no stale rate
      taken_at_print = taken;
      if (!fresh || window.size() < 2) {
        std::printf("no new messages\n");
      } else if (!bandwidth) {
        const double span = window.back().first - window.front().first;
        std::vector<double> periods;
        for (size_t i = 1; i < window.size(); ++i)
          periods.push_back(window[i].first - window[i - 1].first);
        const double k = static_cast<double>(periods.size());
        std::printf("average rate: %.3f\n\tmin: %.6fs max: %.6fs std dev: %.6fs window: %zu\n",
                    span > 0 ? k / span : 0.0, *std::min_element(periods.begin(), periods.end()),
                    *std::max_element(periods.begin(), periods.end()), MeanAndStd(periods).std,
                    window.size());
      } else {
        const double span = window.back().first - window.front().first;
        double bytes = 0;
        uint32_t mn = UINT32_MAX, mx = 0;
        for (const auto& [t, b] : window) bytes += b, mn = std::min(mn, b), mx = std::max(mx, b);
        std::printf(
            "%.2f KB/s from %zu messages\n\tMessage size mean: %.2f KB min: %.2f KB max: %.2f KB\n",
            span > 0 ? bytes / span / 1000.0 : 0.0, window.size(), bytes / window.size() / 1000.0,
            mn / 1000.0, mx / 1000.0);
      }
      std::fflush(stdout);
    }
    if (n == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return 0;
}

}  // namespace
}  // namespace rdh::nodes

int main(int argc, char** argv) {
  using namespace rdh::nodes;
  CLI::App app{
      "Inspect the DDS domain like `ros2 topic` (domain: $ROS_DOMAIN_ID, config: "
      "$CYCLONEDDS_URI)."};
  app.require_subcommand(1);
  Options o;
  auto* list = app.add_subcommand("list", "every topic in the domain");
  list->add_flag("-t,--show-types", o.types, "each topic's type");
  list->add_flag("-v,--verbose", o.verbose, "types, publisher and subscriber counts");
  auto* info = app.add_subcommand("info", "a topic's type, publishers, subscribers and their QoS");
  info->add_flag("-v,--verbose", o.verbose,
                 "every endpoint's reliability, durability, history, liveliness, deadline");
  auto* echo = app.add_subcommand("echo", "print a topic's samples");
  echo->add_option("-n,--count", o.count, "stop after this many samples");
  bool once = false;
  echo->add_flag("--once", once, "print one sample and exit (-n 1)");
  echo->add_flag("--full", o.full, "print every value of long sequences");
  echo->add_option("--field", o.field, "print only this top-level field, e.g. step");
  auto* hz = app.add_subcommand("hz", "measure a topic's rate");
  hz->add_option("--window", o.window, "samples in the window")->check(CLI::Range(2, 1000000));
  auto* bw = app.add_subcommand("bw", "measure a topic's bandwidth");
  bw->add_option("--window", o.window, "samples in the window")->check(CLI::Range(2, 1000000));
  auto* pub = app.add_subcommand(
      "pub", "publish an agent's observation or action given as YAML, like `ros2 topic pub`");
  pub->add_option("-r,--rate", o.rate, "samples per second")->check(CLI::PositiveNumber);
  pub->add_option("-t,--times", o.count, "stop after this many samples");
  bool pub_once = false;
  pub->add_flag("-1,--once", pub_once, "publish one sample, wait for a subscriber's ack, exit");
  for (auto* c : {info, echo, hz, bw, pub}) {
    c->add_option("topic", o.topic, "rt/world/state (DDS) or /world/state (ROS 2)")->required();
  }
  pub->add_option("values", o.values,
                  "the sample, e.g. '{agent: 0, test: true, others: [{kind: 1, x: 0.5}]}' "
                  "(missing fields are 0)")
      ->required();
  for (auto* c : {echo, hz, bw}) {
    c->add_option("--duration", o.duration, "stop after this many seconds");
    c->add_option("--qos-reliability", o.reliability,
                  "the reader's reliability (default: the writers')")
        ->check(CLI::IsMember({"reliable", "best_effort"}));
  }
  auto* node = app.add_subcommand(
      "node", "the domain's participants, like `ros2 node` (each process's, named by its role)");
  node->require_subcommand(1);
  auto* node_list = node->add_subcommand("list", "every participant by name (/sim, /agent_0)");
  node_list->add_flag("-v,--verbose", o.verbose,
                      "each one's host, process, pid and endpoint counts");
  auto* node_info =
      node->add_subcommand("info", "a participant's host, process, publishers and subscribers");
  node_info->add_option("name", o.node, "/agent_0 (or agent_0)")->required();
  for (auto* c : {list, info, echo, hz, bw, pub, node_list, node_info}) {
    c->add_option("--wait", o.wait,
                  "discovery time [s] (echo, hz, bw: the longest wait for a publisher)");
    c->add_flag("--ros2", o.ros2,
                "print ROS 2 names and types (/world/state, rdhnet_msgs/msg/WorldState)");
  }
  RDH_PARSE(app, argc, argv);
  if (once || pub_once) o.count = 1;
  if (!o.topic.empty()) o.topic = DdsTopicName(o.topic);
  return RunMain([&] {
    InstallStopHandlers();
    PubSample sample;
    if (*pub) sample = ParsePub(o);
    dds::Participant p("rdh_topic", dds::DomainFromEnvironment(), "/rdh/viewer");
    if (*list) return List(p, o);
    if (*pub) return Pub(p, o, sample);
    if (*node_list) return NodeList(p, o);
    if (*node_info) return NodeInfo(p, o);
    if (*info) return Info(p, o);
    if (*echo) return Echo(p, o);
    if (*hz) return Rate(p, o, false);
    return Rate(p, o, true);
  });
}
