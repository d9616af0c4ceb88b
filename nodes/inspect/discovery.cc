#include "nodes/inspect/discovery.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <optional>
#include <thread>

#include "nodes/base/process.h"

namespace rdh::nodes::inspect {
namespace {

std::string DurationText(dds_duration_t d) {
  if (d == DDS_INFINITY) return "infinite";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f s", static_cast<double>(d) / 1e9);
  return buf;
}

std::string GuidKey(const dds_guid_t& g) {
  return std::string(reinterpret_cast<const char*>(g.v), 16);
}

std::string PropertyOr(const dds_qos_t* q, const char* name, const std::string& fallback) {
  char* value = nullptr;
  std::string out = fallback;
  if (q && dds_qget_prop(q, name, &value) && value) out = value;
  dds_free(value);
  return out;
}

std::string QosText(const dds_qos_t* q, Endpoint& e) {
  dds_reliability_kind_t rel;
  dds_duration_t blocking;
  if (dds_qget_reliability(q, &rel, &blocking)) {
    e.qos.reliable = rel == DDS_RELIABILITY_RELIABLE;
    e.reliability = e.qos.reliable ? "reliable" : "best_effort";
  }
  dds_durability_kind_t dur;
  if (dds_qget_durability(q, &dur)) {
    e.qos.transient_local = dur == DDS_DURABILITY_TRANSIENT_LOCAL;
    e.durability = dur == DDS_DURABILITY_VOLATILE ? "volatile"
                   : e.qos.transient_local        ? "transient_local"
                                                  : "transient/persistent";
  }
  dds_history_kind_t hist;
  int32_t depth;
  if (dds_qget_history(q, &hist, &depth)) {
    e.history = hist == DDS_HISTORY_KEEP_ALL ? "keep_all" : "keep_last " + std::to_string(depth);
    e.qos.keep_all = hist == DDS_HISTORY_KEEP_ALL;
    e.qos.depth = e.qos.keep_all ? 0 : depth;
  }
  dds_liveliness_kind_t live = DDS_LIVELINESS_AUTOMATIC;
  dds_duration_t lease = DDS_INFINITY;
  dds_qget_liveliness(q, &live, &lease);  // absent: the defaults, automatic and infinite
  dds_duration_t lifespan = DDS_INFINITY;
  dds_qget_lifespan(q, &lifespan);
  e.qos.manual_liveliness = live != DDS_LIVELINESS_AUTOMATIC;
  e.qos.lease = lease == DDS_INFINITY ? OfferedQos::kInfinite : lease;
  e.qos.lifespan = lifespan == DDS_INFINITY ? OfferedQos::kInfinite : lifespan;
  e.liveliness =
      std::string(live == DDS_LIVELINESS_AUTOMATIC               ? "automatic"
                  : live == DDS_LIVELINESS_MANUAL_BY_PARTICIPANT ? "manual_by_participant"
                                                                 : "manual_by_topic") +
      ", lease " + DurationText(lease);
  dds_duration_t deadline = DDS_INFINITY;
  dds_qget_deadline(q, &deadline);
  e.deadline = DurationText(deadline);
  e.qos.deadline = deadline == DDS_INFINITY ? OfferedQos::kInfinite : deadline;
  return e.reliability + ", " + e.durability + ", " + e.history;
}

// ROS 2 nodes by participant GUID, from ros_discovery_info.
using RosGraph = std::map<std::string, std::vector<Node>>;

// Takes what arrived on ros_discovery_info into `graph`: the newest sample of each participant
// names all of its nodes (an empty list: it hosts none now).
void TakeRosGraph(const dds::Reader<msg::ParticipantEntitiesInfo>& reader, RosGraph& graph) {
  reader.Take([&](const msg::ParticipantEntitiesInfo& m) {
    const auto gid = [](const msg::Gid& g) {
      return std::string(reinterpret_cast<const char*>(g.data), sizeof g.data);
    };
    std::vector<Node>& nodes = graph[gid(m.gid)];
    nodes.clear();
    for (const msg::NodeEntitiesInfo& ni : dds::View(m.node_entities_info_seq)) {
      Node n;
      n.announced = true;
      n.ns = ni.node_namespace;
      n.name = ni.node_name;
      for (const auto* seq : {&ni.reader_gid_seq, &ni.writer_gid_seq}) {
        for (const msg::Gid& g : dds::View(*seq)) n.endpoint_keys.push_back(gid(g));
      }
      nodes.push_back(std::move(n));
    }
  });
}

// What the built-in topic readers hold now (other than this tool's own participant).
Discovery Discovered(const dds_guid_t& self, dds_entity_t parts, dds_entity_t pubs,
                     dds_entity_t subs, const RosGraph& graph) {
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
    if (node.key == GuidKey(self)) continue;
    const auto ros = graph.find(node.key);
    if (ros == graph.end()) {
      out.nodes.push_back(node);
      continue;
    }
    for (const Node& r : ros->second) {  // the participant's ROS 2 nodes, where it runs
      Node n = node;
      n.name = r.name;
      n.ns = r.ns;
      n.announced = true;
      n.endpoint_keys = r.endpoint_keys;
      out.nodes.push_back(std::move(n));
    }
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
      e.key = GuidKey(s->key);
      e.topic = s->topic_name ? s->topic_name : "";
      e.type = s->type_name ? s->type_name : "";
      e.participant_key = GuidKey(s->participant_key);
      // RTPS entity kinds: 0x02 writer and 0x07 reader with a key, 0x03 and 0x04 without.
      const unsigned kind = s->key.v[15] & 0x3fu;
      e.keyed = kind == 0x02u || kind == 0x07u;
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

}  // namespace

std::string Ros2TopicName(const std::string& dds) {
  return dds.rfind("rt/", 0) == 0 ? dds.substr(2) : dds;
}
std::string DdsTopicOf(const std::string& ros2_or_dds) {
  return ros2_or_dds.rfind('/', 0) == 0 ? DdsTopicName(ros2_or_dds) : ros2_or_dds;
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

std::string DdsTypeName(const std::string& ros2) {
  const std::string mid = "/msg/";
  const size_t at = ros2.find(mid);
  if (at == std::string::npos || at == 0 || at + mid.size() == ros2.size()) return ros2;
  return ros2.substr(0, at) + "::msg::dds_::" + ros2.substr(at + mid.size()) + "_";
}

bool Node::Owns(const Endpoint& e) const {
  if (!announced) return e.participant_key == key;
  return std::find(endpoint_keys.begin(), endpoint_keys.end(), e.key) != endpoint_keys.end();
}

void SetNamespaces(Discovery& d) {
  for (Node& n : d.nodes) {
    if (n.announced) continue;  // named by ros_discovery_info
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

DiscoveryWatch::DiscoveryWatch(dds::Participant& p) {
  dds::Check(dds_get_guid(p.handle(), &self_), "own guid");
  parts_ =
      dds::Check(dds_create_reader(p.handle(), DDS_BUILTIN_TOPIC_DCPSPARTICIPANT, nullptr, nullptr),
                 "participant reader");
  pubs_ =
      dds::Check(dds_create_reader(p.handle(), DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr),
                 "publication reader");
  subs_ = dds::Check(
      dds_create_reader(p.handle(), DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION, nullptr, nullptr),
      "subscription reader");
}

DiscoveryWatch::~DiscoveryWatch() {
  dds_delete(parts_);
  dds_delete(pubs_);
  dds_delete(subs_);
}

std::vector<Endpoint> DiscoveryWatch::Endpoints() const { return Read({}).endpoints; }

Discovery DiscoveryWatch::Read(const RosGraph& graph) const {
  return Discovered(self_, parts_, pubs_, subs_, graph);
}

Discovery Discover(dds::Participant& p, double wait,
                   const std::function<bool(const std::vector<Endpoint>&)>& enough) {
  const DiscoveryWatch watch(p);
  // The ROS 2 graph, where this identity may read it (an older keystore's may not: then nodes
  // are named from discovery alone).
  std::optional<dds::Reader<msg::ParticipantEntitiesInfo>> ros_graph;
  try {
    ros_graph.emplace(p, dds::kRosDiscoveryTopic, dds::Profile::kRosGraph);
  } catch (const dds::DdsError&) {
  }
  RosGraph graph;
  const double start = MonotonicSeconds();
  Discovery out;
  while (true) {
    const double left = wait - (MonotonicSeconds() - start);
    std::this_thread::sleep_for(
        std::chrono::duration<double>(std::clamp(enough ? std::min(left, 0.1) : left, 0.0, wait)));
    if (ros_graph) TakeRosGraph(*ros_graph, graph);
    out = watch.Read(graph);
    if ((enough && enough(out.endpoints)) || MonotonicSeconds() - start >= wait ||
        StopRequested()) {
      break;
    }
  }
  if (ros_graph) dds_delete(ros_graph->handle());
  return out;
}

}  // namespace rdh::nodes::inspect
