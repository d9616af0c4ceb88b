// rdh_topic: inspect a DDS domain the way `ros2 topic` does, with no ROS 2 installation.
//   list            every topic in the domain (-t: with its type; from discovery: any vendor's)
//   info TOPIC      its type, and each publisher / subscriber with participant and QoS
//   echo TOPIC      print samples of the project's types readably (any other type, or --raw:
//                   its serialized bytes)
//   hz TOPIC        the publishing rate (from the samples' source timestamps), of any type
//   bw TOPIC        the bandwidth (serialized bytes per second), of any type
//   delay TOPIC     each sample's age on arrival (from its source timestamp), of any type
//   type TOPIC      its type; find TYPE: the topics of that type
//   pub TOPIC VALUES  publish an observation or an action written as YAML, like `ros2 topic pub`
//   node list       every participant (a node of the project is one), like `ros2 node list`
//   node info NAME  a participant's host, process, publishers and subscribers
//   interface list / show TYPE   the project's message definitions, like `ros2 interface`
//   bag record TOPIC... / info FILE / play FILE   record to an MCAP file, describe one, play it
//                   again, like `ros2 bag`
// TOPIC is a DDS name (rt/agent_0/observation) or a ROS 2 one (/agent_0/observation); --ros2
// prints ROS 2 names and types (rdhnet_msgs/msg/Observation).
#include <dds/ddsi/ddsi_serdata.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <deque>
#include <filesystem>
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
#include "nodes/inspect/discovery.h"
#include "nodes/inspect/interfaces.h"
#include "nodes/inspect/mcap.h"
#include "nodes/inspect/raw.h"
#include "nodes/inspect/samples.h"

namespace rdh::nodes {
namespace {

using namespace inspect;

// ---- commands ----------------------------------------------------------------------------------

struct Options {
  std::string topic;                // as a DDS name (rt/world/state)
  std::string topic_arg;            // as given (/world/state, world/state, rt/world/state, KS)
  std::string values;               // pub: the sample as YAML
  double rate = 1.0;                // pub: how often [Hz]; bag play: how many times faster
  std::string node;                 // node info: the participant's name (/agent_0 or agent_0)
  std::string interface;            // interface show: Observation, rdhnet_msgs/msg/Observation, ...
  std::string type;                 // find: a DDS or ROS 2 type name
  double wait = 1.5;                // [s] discovery time
  double duration = 0;              // [s] echo/hz/bw/delay/bag record: how long (0: until Ctrl-C)
  int count = 0;                    // echo: stop after this many samples (0 = unlimited)
  int window = 10000;               // hz/bw/delay: samples in the window
  bool full = false;                // echo: every value of long sequences (--raw: every byte)
  bool raw = false;                 // echo: the serialized bytes, whatever the type
  bool csv = false;                 // echo: each sample as one line of comma-separated values
  bool verbose = false;             // list, node list: endpoint counts; info: every QoS policy
  bool types = false;               // list: each topic's type
  bool ros2 = false;                // print ROS 2 names and types
  std::string field;                // echo: only this top-level field
  std::vector<std::string> topics;  // bag record: the topics, as given
  bool all = false;                 // bag record: every topic with a publisher
  std::string bag;                  // bag record: the file to write; bag info, play: to read
  // echo/hz/bw/delay: the reader's reliable | best_effort (default: what the writers offer)
  std::string reliability;
  std::string TopicName(const std::string& dds) const { return ros2 ? Ros2TopicName(dds) : dds; }
  std::string TypeName(const std::string& dds) const { return ros2 ? Ros2TypeName(dds) : dds; }
  // The names looked for: 'rt/chatter', or 'KS' or 'rt/KS' for a name with neither prefix.
  std::string Sought() const {
    return topic_arg == topic || topic_arg.rfind('/', 0) == 0
               ? "'" + topic + "'"
               : "'" + topic_arg + "' or '" + topic + "'";
  }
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

// The topic a name given on the command line means among `all`: the name as given when a topic
// of exactly that name exists (a plain DDS topic such as ddsperf's KS), else its DDS form
// (chatter and /chatter are rt/chatter, as ROS 2 maps them).
std::string Resolve(const Options& o, const std::vector<Endpoint>& all) {
  const bool exact = std::any_of(all.begin(), all.end(),
                                 [&o](const Endpoint& e) { return e.topic == o.topic_arg; });
  return exact ? o.topic_arg : o.topic;
}

// The topic named on the command line and its endpoints among `all` (none: not found), or with
// `writers_only` only its writers.
struct TopicEndpoints {
  std::string topic;
  std::vector<Endpoint> endpoints;
};
TopicEndpoints Select(const Options& o, const std::vector<Endpoint>& all, bool writers_only) {
  TopicEndpoints out;
  std::copy_if(all.begin(), all.end(), std::back_inserter(out.endpoints), [&](const Endpoint& e) {
    return (e.writer || !writers_only) && (e.topic == o.topic || e.topic == o.topic_arg);
  });
  out.topic = Resolve(o, out.endpoints);
  std::erase_if(out.endpoints, [&out](const Endpoint& e) { return e.topic != out.topic; });
  return out;
}

// The same, discovered for the whole wait, or with `writers_only` as soon as a writer is seen.
TopicEndpoints EndpointsOf(dds::Participant& p, const Options& o, bool writers_only = false) {
  const auto seen = [&](const std::vector<Endpoint>& all) {
    return !Select(o, all, writers_only).endpoints.empty();
  };
  return Select(o,
                writers_only ? Discover(p, o.wait, seen).endpoints : Discover(p, o.wait).endpoints,
                writers_only);
}

int Info(dds::Participant& p, const Options& o) {
  const auto [topic, found] = EndpointsOf(p, o);
  if (found.empty()) {
    std::fprintf(stderr, "topic %s not found in the domain (after %.1f s)\n", o.Sought().c_str(),
                 o.wait);
    return 1;
  }
  std::printf("Topic: %s\nType: %s\n", o.TopicName(topic).c_str(),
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

// `ros2 topic type`: the topic's type (each of them, if its endpoints disagree).
int Type(dds::Participant& p, const Options& o) {
  std::set<std::string> types;
  for (const Endpoint& e : EndpointsOf(p, o).endpoints) types.insert(o.TypeName(e.type));
  if (types.empty()) {
    std::fprintf(stderr, "topic %s not found in the domain (after %.1f s)\n", o.Sought().c_str(),
                 o.wait);
    return 1;
  }
  for (const std::string& t : types) std::printf("%s\n", t.c_str());
  return 0;
}

// `ros2 topic find`: every topic of a type, given by its DDS name
// (rdhnet_msgs::msg::dds_::Action_) or its ROS 2 one (rdhnet_msgs/msg/Action); none is no error.
int Find(dds::Participant& p, const Options& o) {
  std::set<std::string> topics;
  for (const Endpoint& e : Discover(p, o.wait).endpoints) {
    if (e.type == o.type || Ros2TypeName(e.type) == o.type) topics.insert(o.TopicName(e.topic));
  }
  for (const std::string& t : topics) std::printf("%s\n", t.c_str());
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
        if (n->Owns(e)) ++(e.writer ? pubs : subs);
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
        if (n.Owns(e) && e.writer == writer) {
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

// Writes `sample` on `topic` with the project's QoS for it, once (after a reader matched, and
// until it acknowledged) or at `rate` until stopped.
template <typename T>
int Publish(dds::Participant& p, const Options& o, const T& sample) {
  const dds::Writer<T> writer = [&] {
    try {
      return dds::Writer<T>(p, o.topic, dds::Profile::kLockstep);
    } catch (const dds::DdsError& e) {
      if (std::string(e.what()).find("Not Allowed By Security") == std::string::npos) throw;
      throw dds::DdsError(std::string(e.what()) +
                          " (with DDS Security rdh_topic is the viewer, /rdh/viewer, which writes "
                          "nothing; ROS_SECURITY_ENCLAVE_OVERRIDE=/rdh/sim lets it write "
                          "observations, /rdh/agent_<i> agent i's action)");
    }
  }();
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

// A reader on a topic, and what it reads: one of the project's types (decoded), or, for any
// other type and with --raw, the serialized bytes (`known` null).
struct Subscription {
  dds_entity_t reader = 0;
  const KnownType* known = nullptr;
  std::string topic, type;
};

// A reader on `topic` whose QoS matches what `writers`, its writers, offer (transient-local when
// they all are, so `echo` of a latched topic shows its last sample). None: the topic is refused.
Subscription ReaderFor(dds::Participant& p, const Options& o, const std::string& topic,
                       const std::vector<Endpoint>& writers) {
  if (writers.empty()) {
    char wait[32];
    std::snprintf(wait, sizeof(wait), "%.1f", o.wait);
    throw std::runtime_error("topic " + o.Sought() + " has no publisher in the domain (after " +
                             wait + " s); see `rdh_topic list`");
  }
  Subscription sub;
  sub.topic = topic;
  sub.type = writers[0].type;
  const auto it = KnownTypes().find(sub.type);
  if (it != KnownTypes().end() && !o.raw) sub.known = &it->second;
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
  dds::SetTypeHash(q, sub.type);
  const dds_entity_t t = sub.known != nullptr
                             ? p.Topic(sub.known->descriptor, topic)
                             : CreateRawTopic(p.handle(), topic, sub.type, writers[0].keyed);
  sub.reader = dds::Check(dds_create_reader(p.handle(), t, q, nullptr), "reader on " + topic);
  dds_delete_qos(q);
  return sub;
}

// A reader on the topic named on the command line, once a writer of it is discovered.
Subscription SubscribeTo(dds::Participant& p, const Options& o) {
  const auto [topic, writers] = EndpointsOf(p, o, /*writers_only=*/true);
  return ReaderFor(p, o, topic, writers);
}

bool TimeUp(const Options& o, double start) {
  return StopRequested() || (o.duration > 0 && MonotonicSeconds() - start >= o.duration);
}

// The take loop of echo, hz, bw, delay and bag record: every valid sample's serialized form,
// each reader's 64 at a time in turn, until the duration is up, Ctrl-C, or `each` (given the
// reader's index in `readers`) returns false. `round` runs after every round of takes, and at
// least every 50 ms; when every reader was empty the loop sleeps until a sample arrives, so a
// sample is taken as soon as it is there (delay measures its age at that moment).
template <class Each, class Round>
void TakeSerialized(std::span<const dds_entity_t> readers, const Options& o, Each each,
                    Round round) {
  const double start = MonotonicSeconds();
  dds::WaitSet arrivals;
  for (const dds_entity_t r : readers) arrivals.Attach(r);
  ddsi_serdata* buf[64];
  dds_sample_info_t info[64];
  bool more = true;
  while (more && !TimeUp(o, start)) {
    bool any = false;
    for (size_t k = 0; k < readers.size(); ++k) {
      const dds_return_t n = dds::Check(dds_takecdr(readers[k], buf, 64, info, 0), "take");
      for (int i = 0; i < n; ++i) {
        if (more && info[i].valid_data) more = each(k, info[i], buf[i]);
        ddsi_serdata_unref(buf[i]);
      }
      any = any || n > 0;
    }
    round();
    if (!any) arrivals.Wait(std::chrono::milliseconds(50));
  }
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

// A printed sample as `ros2 topic echo --csv` prints one: its values in order, nested ones
// flattened, comma-separated, no names.
std::string CsvLine(const std::string& yaml) {
  std::string line;
  const std::function<void(const YAML::Node&)> add = [&](const YAML::Node& n) {
    if (n.IsMap()) {
      for (const auto& kv : n) add(kv.second);
    } else if (n.IsSequence()) {
      for (const auto& v : n) add(v);
    } else {
      line += (line.empty() ? "" : ",") + (n.IsNull() ? std::string() : n.Scalar());
    }
  };
  add(YAML::Load(yaml));
  return line + "\n";
}

int Echo(dds::Participant& p, const Options& o) {
  const Subscription sub = SubscribeTo(p, o);
  if (sub.known == nullptr && !o.field.empty()) {
    throw std::runtime_error("echo --field: " + sub.topic + " is shown as raw bytes (type " +
                             sub.type + ", not one of rdhnet's), which have no fields");
  }
  if (sub.known == nullptr && o.csv) {
    throw std::runtime_error("echo --csv: " + sub.topic + " is shown as raw bytes (type " +
                             sub.type + ", not one of rdhnet's), which have no values to list");
  }
  // A type rdh_topic cannot decode, or --raw: each sample's bytes.
  const auto print = [&sub, &o](const ddsi_serdata* d) -> std::string {
    if (sub.known == nullptr) return PrintRaw(sub.type, SerializedBytes(d), o.full ? 0 : 256);
    const dds_topic_descriptor_t* desc = sub.known->descriptor;
    void* sample = dds_alloc(desc->m_size);  // zeroed, as deserializing into it expects
    const bool ok = ddsi_serdata_to_sample(d, sample, nullptr, nullptr);
    std::string text = ok ? sub.known->print(sample, o.full || o.csv)
                          : "# a sample that does not deserialize as " + sub.type + "\n";
    dds_sample_free(sample, desc, DDS_FREE_ALL);
    if (!o.field.empty()) text = FieldOf(text, o.field);
    return ok && o.csv ? CsvLine(text) : text;
  };
  int shown = 0;
  TakeSerialized(
      {&sub.reader, 1}, o,
      [&](size_t, const dds_sample_info_t&, const ddsi_serdata* d) {
        std::printf("%s%s", print(d).c_str(), o.csv ? "" : "---\n");
        return o.count == 0 || ++shown < o.count;
      },
      [] { std::fflush(stdout); });
  return 0;
}

// `ros2 bag record -s mcap`: every sample of `o.topics` as received, into one MCAP file, until
// the duration is up or Ctrl-C.
int Record(dds::Participant& p, const Options& o) {
  struct Recorded {
    Subscription sub;
    std::vector<OfferedQos> offered;  // its writers' QoS, for the channel's metadata
    uint16_t channel = 0;
    uint32_t sequence = 0;
  };
  // Each topic as echo would read it, the bytes as received whatever the type.
  const auto one_topic = [&o](const std::string& name) {
    Options one = o;
    one.topic_arg = name;
    one.topic = DdsTopicName(name);
    one.raw = true;
    return one;
  };
  std::vector<Options> wanted;
  for (const std::string& t : o.topics) wanted.push_back(one_topic(t));
  // One discovery for all of them: the whole wait for -a, else until each named one has a writer.
  const std::vector<Endpoint> found =
      o.all ? Discover(p, o.wait).endpoints
            : Discover(p, o.wait, [&wanted](const std::vector<Endpoint>& all) {
                return std::all_of(wanted.begin(), wanted.end(), [&all](const Options& one) {
                  return !Select(one, all, /*writers_only=*/true).endpoints.empty();
                });
              }).endpoints;
  if (o.all) {  // every topic with a publisher now (DDS names, so each resolves exactly)
    std::set<std::string> names;
    for (const Endpoint& e : found) {
      // ros_discovery_info is the ROS 2 graph, discovery data that ros2 bag leaves out too.
      if (e.writer && e.topic != dds::kRosDiscoveryTopic) names.insert(e.topic);
    }
    for (const std::string& t : names) wanted.push_back(one_topic(t));
    if (wanted.empty()) throw std::runtime_error("bag record -a: no topic has a publisher");
  }
  std::vector<Recorded> topics;
  std::vector<dds_entity_t> readers;
  for (const Options& one : wanted) {  // every topic found before the file exists
    const auto [topic, writers] = Select(one, found, /*writers_only=*/true);
    Recorded& r = topics.emplace_back(Recorded{ReaderFor(p, one, topic, writers)});
    for (const Endpoint& e : writers) r.offered.push_back(e.qos);
    readers.push_back(r.sub.reader);
  }
  McapWriter bag(o.bag);
  for (Recorded& r : topics) {
    r.channel = bag.AddChannel(Ros2TopicName(r.sub.topic), Ros2TypeName(r.sub.type),
                               Ros2MsgSchema(r.sub.type), Rosbag2QosProfiles(r.offered));
  }
  std::printf("recording %zu topic(s) to %s (Ctrl-C to stop)\n", topics.size(), o.bag.c_str());
  std::fflush(stdout);
  uint64_t messages = 0;
  TakeSerialized(
      readers, o,
      [&](size_t k, const dds_sample_info_t& info, const ddsi_serdata* d) {
        Recorded& r = topics[k];
        bag.Write(r.channel, r.sequence++, static_cast<uint64_t>(dds_time()),
                  static_cast<uint64_t>(info.source_timestamp), SerializedBytes(d));
        ++messages;
        return true;
      },
      [] {});
  bag.Close();
  std::printf("recorded %llu messages on %zu topic(s) to %s\n",
              static_cast<unsigned long long>(messages), topics.size(), o.bag.c_str());
  return 0;
}

// `ros2 bag play`: a recording's messages published again on their topics, in the file's order,
// spaced as their publishers wrote them (source timestamps; the receive times bunch up where a
// take got several) or `o.rate` times faster, by raw writers that match the project's readers.
int Play(dds::Participant& p, const Options& o) {
  const McapFile bag = ReadMcap(o.bag);  // a bad file fails before anything is published
  const McapInfo& info = bag.info;
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);  // also matches latched readers
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 100);
  struct Player {
    dds_entity_t writer;
    std::string topic;
  };
  std::map<uint16_t, Player> writers;  // by channel id
  for (const McapChannelInfo& ch : info.channels) {
    if (ch.type.empty()) {
      std::fprintf(stderr, "bag play: %s has no type in the file: not played\n", ch.topic.c_str());
      continue;
    }
    // A ROS 2 name goes back to its DDS name; a plain DDS topic was recorded as it is.
    const std::string topic = ch.topic.rfind('/', 0) == 0 ? DdsTopicName(ch.topic) : ch.topic;
    const dds_entity_t t = CreateRawTopic(p.handle(), topic, DdsTypeName(ch.type), false);
    dds::SetTypeHash(q, DdsTypeName(ch.type));
    writers[ch.id] = {
        dds::Check(dds_create_writer(p.handle(), t, q, nullptr), "writer on " + topic), topic};
  }
  dds_delete_qos(q);
  // Discovery first, so that readers already running match before the first sample.
  const double until = MonotonicSeconds() + o.wait;
  while (MonotonicSeconds() < until && !StopRequested())
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  std::printf("playing %llu messages on %zu topic(s) from %s at %gx\n",
              static_cast<unsigned long long>(info.messages), writers.size(), o.bag.c_str(),
              o.rate);
  std::fflush(stdout);
  const double start = MonotonicSeconds();
  uint64_t played = 0;
  for (const McapMessage& m : bag.messages) {
    const auto w = writers.find(m.channel);
    if (w == writers.end()) continue;
    const double due = start + (m.publish_time - info.first_publish_time) / 1e9 / o.rate;
    while (MonotonicSeconds() < due && !StopRequested())
      std::this_thread::sleep_for(std::chrono::microseconds(
          std::min<int64_t>(20000, static_cast<int64_t>((due - MonotonicSeconds()) * 1e6) + 1)));
    if (StopRequested()) break;
    dds::Check(WriteRaw(w->second.writer, bag.Data(m)), "write on " + w->second.topic);
    ++played;
  }
  for (const auto& [id, w] : writers) dds_wait_for_acks(w.writer, DDS_SECS(2));
  std::printf("played %llu messages\n", static_cast<unsigned long long>(played));
  return 0;
}

// `ros2 bag info`: what a recording holds, topic by topic.
int BagInfo(const Options& o) {
  const McapInfo info = ReadMcap(o.bag).info;
  const double span = (info.last_log_time - info.first_log_time) / 1e9;
  std::printf(
      "Files:             %s\nBag size:          %.1f KiB\nStorage id:        mcap\n"
      "Profile:           %s\nDuration:          %.3fs\nMessages:          %llu\n"
      "Topic information:\n",
      o.bag.c_str(), std::filesystem::file_size(o.bag) / 1024.0, info.profile.c_str(), span,
      static_cast<unsigned long long>(info.messages));
  for (const McapChannelInfo& ch : info.channels) {
    std::printf("  Topic: %s | Type: %s | Count: %llu | Serialization Format: %s | Schema: %s\n",
                ch.topic.c_str(), ch.type.empty() ? "?" : ch.type.c_str(),
                static_cast<unsigned long long>(ch.messages), ch.message_encoding.c_str(),
                ch.schema_encoding.empty() ? "none" : ch.schema_encoding.c_str());
  }
  return 0;
}

// What hz, bw and delay measure over their window of samples.
enum class Measure { kRate, kBandwidth, kDelay };

// hz, bw and delay: each sample's source timestamp, serialized size and age on arrival.
int Rate(dds::Participant& p, const Options& o, Measure measure) {
  const dds_entity_t reader = SubscribeTo(p, o).reader;
  struct Arrival {
    double stamp;  // [s] the writer's clock, so a batch taken at once keeps its spacing
    uint32_t bytes;
    double delay;  // [s] taken at, on this host's clock, minus the stamp
    bool operator<(const Arrival& b) const { return stamp < b.stamp; }
  };
  std::deque<Arrival> window;
  double last_print = MonotonicSeconds();
  uint64_t taken = 0, taken_at_print = 0;
  bool unsorted = false;
  TakeSerialized(
      {&reader, 1}, o,
      [&](size_t, const dds_sample_info_t& info, const ddsi_serdata* d) {
        const double stamp = static_cast<double>(info.source_timestamp) / 1e9;
        unsorted = unsorted || (!window.empty() && stamp < window.back().stamp);
        window.push_back(
            {stamp, ddsi_serdata_size(d), static_cast<double>(dds_time()) / 1e9 - stamp});
        if (static_cast<int>(window.size()) > o.window) window.pop_front();
        ++taken;
        return true;
      },
      [&] {
        // Several writers' samples may interleave out of time order: keep the window sorted.
        if (unsorted) std::sort(window.begin(), window.end());
        unsorted = false;
        const double now = MonotonicSeconds();
        if (now - last_print < 1.0) return;
        last_print = now;
        const bool fresh = taken > taken_at_print;  // a publisher that stopped shows no stale rate
        taken_at_print = taken;
        const double span = window.empty() ? 0.0 : window.back().stamp - window.front().stamp;
        if (!fresh || window.size() < 2) {
          std::printf("no new messages\n");
        } else if (measure == Measure::kRate) {
          std::vector<double> periods;
          for (size_t i = 1; i < window.size(); ++i)
            periods.push_back(window[i].stamp - window[i - 1].stamp);
          const double k = static_cast<double>(periods.size());
          std::printf("average rate: %.3f\n\tmin: %.6fs max: %.6fs std dev: %.6fs window: %zu\n",
                      span > 0 ? k / span : 0.0, *std::min_element(periods.begin(), periods.end()),
                      *std::max_element(periods.begin(), periods.end()), MeanAndStd(periods).std,
                      window.size());
        } else if (measure == Measure::kDelay) {
          std::vector<double> delays;
          for (const Arrival& a : window) delays.push_back(a.delay);
          const MeanStd m = MeanAndStd(delays);
          std::printf("average delay: %.6f\n\tmin: %.6fs max: %.6fs std dev: %.6fs window: %zu\n",
                      m.mean, *std::min_element(delays.begin(), delays.end()),
                      *std::max_element(delays.begin(), delays.end()), m.std, window.size());
        } else {
          double bytes = 0;
          uint32_t mn = UINT32_MAX, mx = 0;
          for (const Arrival& a : window)
            bytes += a.bytes, mn = std::min(mn, a.bytes), mx = std::max(mx, a.bytes);
          std::printf(
              "%.2f KB/s from %zu messages\n\tMessage size mean: %.2f KB min: %.2f KB max: %.2f "
              "KB\n",
              span > 0 ? bytes / span / 1000.0 : 0.0, window.size(), bytes / window.size() / 1000.0,
              mn / 1000.0, mx / 1000.0);
        }
        std::fflush(stdout);
      });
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
  echo->add_flag("--full", o.full, "print every value of long sequences (--raw: every byte)");
  echo->add_flag("--raw", o.raw,
                 "print the serialized bytes (CDR, as hex), as for a type rdh_topic does not know");
  echo->add_option("--field", o.field, "print only this top-level field, e.g. step")
      ->excludes(echo->get_option("--raw"));
  echo->add_flag("--csv", o.csv,
                 "print each sample as one line of comma-separated values (every value, in "
                 "order; like ros2 topic echo --csv)")
      ->excludes(echo->get_option("--raw"));
  auto* hz = app.add_subcommand("hz", "measure a topic's rate");
  hz->add_option("--window", o.window, "samples in the window")->check(CLI::Range(2, 1000000));
  auto* bw = app.add_subcommand("bw", "measure a topic's bandwidth");
  bw->add_option("--window", o.window, "samples in the window")->check(CLI::Range(2, 1000000));
  auto* delay = app.add_subcommand(
      "delay",
      "measure each sample's age on arrival (from its source timestamp: the publisher's clock "
      "must agree with this host's, as on one host or with NTP/PTP)");
  delay->add_option("--window", o.window, "samples in the window")->check(CLI::Range(2, 1000000));
  auto* type = app.add_subcommand("type", "print a topic's type");
  auto* find = app.add_subcommand("find", "list the topics of a type");
  find->add_option("type", o.type,
                   "rdhnet_msgs/msg/Action (ROS 2) or rdhnet_msgs::msg::dds_::Action_")
      ->required();
  auto* pub = app.add_subcommand(
      "pub", "publish an agent's observation or action given as YAML, like `ros2 topic pub`");
  pub->add_option("-r,--rate", o.rate, "samples per second")->check(CLI::PositiveNumber);
  pub->add_option("-t,--times", o.count, "stop after this many samples");
  bool pub_once = false;
  pub->add_flag("-1,--once", pub_once, "publish one sample, wait for a subscriber's ack, exit");
  for (auto* c : {info, echo, hz, bw, delay, type, pub}) {
    c->add_option("topic", o.topic, "rt/world/state (DDS) or /world/state (ROS 2)")->required();
  }
  pub->add_option("values", o.values,
                  "the sample, e.g. '{agent: 0, test: true, others: [{kind: 1, x: 0.5}]}' "
                  "(missing fields are 0)")
      ->required();
  for (auto* c : {echo, hz, bw, delay}) {
    c->add_option("--duration", o.duration, "stop after this many seconds");
    c->add_option("--qos-reliability", o.reliability,
                  "the reader's reliability (default: the writers')")
        ->check(CLI::IsMember({"reliable", "best_effort"}));
  }
  auto* bag = app.add_subcommand(
      "bag",
      "record topics to an MCAP file, describe one, play one, like `ros2 bag` (mcap storage)");
  bag->require_subcommand(1);
  auto* bag_record = bag->add_subcommand(
      "record",
      "every sample of the topics, as received (CDR), with the .msg schemas of the "
      "project's types: a file ros2 bag, Foxglove and PlotJuggler open");
  auto* record_topics =
      bag_record->add_option("topics", o.topics, "rt/world/state (DDS) or /world/state (ROS 2)");
  bag_record->add_flag("-a,--all", o.all, "every topic that has a publisher when it starts")
      ->excludes(record_topics);
  bag_record->callback([&] {
    if (o.topics.empty() && !o.all) throw CLI::ValidationError("bag record", "name topics or -a");
  });
  bag_record->add_option("-o,--output", o.bag, "the file (default: rdh_<date>-<time>.mcap)");
  bag_record->add_option("--duration", o.duration, "stop after this many seconds");
  auto* bag_info = bag->add_subcommand("info", "the topics, types and message counts of a file");
  bag_info->add_option("file", o.bag, "an .mcap file")->required();
  auto* bag_play = bag->add_subcommand(
      "play", "publish a file's messages again on their topics, spaced as they were recorded");
  bag_play->add_option("file", o.bag, "an .mcap file")->required();
  bag_play->add_option("-r,--rate", o.rate, "play this many times faster")
      ->check(CLI::PositiveNumber);
  auto* node = app.add_subcommand(
      "node", "the domain's participants, like `ros2 node` (each process's, named by its role)");
  node->require_subcommand(1);
  auto* node_list = node->add_subcommand("list", "every participant by name (/sim, /agent_0)");
  node_list->add_flag("-v,--verbose", o.verbose,
                      "each one's host, process, pid and endpoint counts");
  auto* node_info =
      node->add_subcommand("info", "a participant's host, process, publishers and subscribers");
  node_info->add_option("name", o.node, "/agent_0 (or agent_0)")->required();
  auto* interface = app.add_subcommand(
      "interface", "the project's message definitions (.msg), like `ros2 interface`");
  interface->require_subcommand(1);
  auto* interface_list = interface->add_subcommand("list", "every message type of rdhnet_msgs");
  auto* interface_show = interface->add_subcommand(
      "show", "a message's definition, nested messages indented under their field");
  interface_show
      ->add_option(
          "type", o.interface,
          "Observation, rdhnet_msgs/msg/Observation or rdhnet_msgs::msg::dds_::Observation_")
      ->required();
  for (auto* c : {list, info, echo, hz, bw, delay, type, find, pub, bag_record, bag_play, node_list,
                  node_info}) {
    c->add_option("--wait", o.wait,
                  "discovery time [s] (echo, hz, bw, delay: the longest wait for a publisher)");
    c->add_flag("--ros2", o.ros2,
                "print ROS 2 names and types (/world/state, rdhnet_msgs/msg/WorldState)");
  }
  RDH_PARSE(app, argc, argv);
  if (once || pub_once) o.count = 1;
  o.topic_arg = o.topic;
  if (!o.topic.empty()) o.topic = DdsTopicName(o.topic);
  if (*bag_record && o.bag.empty()) {
    char name[64];
    const std::time_t now = std::time(nullptr);
    std::strftime(name, sizeof name, "rdh_%Y%m%d-%H%M%S.mcap", std::localtime(&now));
    o.bag = name;
  }
  return RunMain([&] {
    if (*interface_list) {  // no DDS: compiled-in definitions
      for (const auto& [name, text] : Interfaces())
        std::printf("rdhnet_msgs/msg/%s\n", name.c_str());
      return 0;
    }
    if (*interface_show) {
      std::printf("%s", ShowInterface(o.interface).c_str());
      return 0;
    }
    if (*bag_info) return BagInfo(o);  // no DDS: a file
    InstallStopHandlers();
    PubSample sample;
    if (*pub) sample = ParsePub(o);
    dds::Participant p("rdh_topic", dds::DomainFromEnvironment(), "/rdh/viewer");
    if (*list) return List(p, o);
    if (*bag_record) return Record(p, o);
    if (*bag_play) return Play(p, o);
    if (*pub) return Pub(p, o, sample);
    if (*node_list) return NodeList(p, o);
    if (*node_info) return NodeInfo(p, o);
    if (*info) return Info(p, o);
    if (*echo) return Echo(p, o);
    if (*type) return Type(p, o);
    if (*find) return Find(p, o);
    if (*hz) return Rate(p, o, Measure::kRate);
    if (*delay) return Rate(p, o, Measure::kDelay);
    return Rate(p, o, Measure::kBandwidth);
  });
}
