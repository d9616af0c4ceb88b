#pragma once
// What DDS discovery shows of a domain: every participant and endpoint, of any vendor, with its
// QoS, and the mapping between DDS and ROS 2 names (rdh_topic's list, info and node commands).
#include <dds/dds.h>

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "nodes/dds/dds.h"

namespace rdh::nodes::inspect {

// An endpoint's QoS in numbers, as ROS 2 describes a profile (rmw_qos_profile_t; durations in ns,
// kInfinite for none). rosbag2 records the writers' ones as a channel's offered_qos_profiles.
struct OfferedQos {
  static constexpr int64_t kInfinite = INT64_MAX;
  bool keep_all = false;
  int32_t depth = 1;  // keep-last depth (0 with keep_all)
  bool reliable = true, transient_local = false;
  bool manual_liveliness = false;  // by topic or participant; ROS 2 knows manual_by_topic
  int64_t deadline = kInfinite, lifespan = kInfinite, lease = kInfinite;
};

// One writer (publisher) or reader (subscriber) as discovery shows it, with its QoS as text.
struct Endpoint {
  bool writer = false;
  std::string key;  // its GUID (16 bytes)
  std::string topic, type;
  std::string participant;      // its participant's name ("?" if not announced)
  std::string participant_key;  // its participant's GUID, as the bytes of Node::key
  std::string reliability, durability, history, liveliness, deadline;  // as `info -v` prints them
  OfferedQos qos;
  bool keyed = false;  // its topic's type has a key (the entity kind in its GUID says so)
};

// A node as discovery shows it. Where its participant publishes ros_discovery_info (every
// process of the project, and every ROS 2 node), each node named there, with its namespace and
// its endpoints, as `ros2 node list` shows it. Otherwise the participant itself: its entity name,
// and a namespace from its status topic. Where it runs comes from what Cyclone adds to the
// participant's QoS properties (other vendors may leave them out: "?").
struct Node {
  std::string key;  // the participant's GUID (16 bytes)
  std::string name, host = "?", process = "?", pid = "?";
  // "/rdh/lab" from ros_discovery_info; otherwise "/lab" when the participant publishes
  // rt/lab/<name>/status.
  std::string ns;
  bool announced = false;  // named by ros_discovery_info (else: the participant itself)
  // The GUIDs of its endpoints, when announced (otherwise it owns every one of its participant).
  std::vector<std::string> endpoint_keys;
  std::string FullName() const { return (ns == "/" ? "" : ns) + "/" + name; }
  bool Owns(const Endpoint& e) const;
};

struct Discovery {
  std::vector<Node> nodes;  // in discovery order
  std::vector<Endpoint> endpoints;
};

// DDS names to ROS 2's and back: rt/a/b <-> /a/b, rdhnet_msgs::msg::dds_::T_ <-> rdhnet_msgs/msg/T.
std::string Ros2TopicName(const std::string& dds);
std::string DdsTopicName(const std::string& name);
// The DDS topic of a name as a bag or a Foxglove client gives it: a ROS 2 name (/a/b) maps to
// rt/a/b; any other (a plain DDS topic such as ddsperf's KS) is already one.
std::string DdsTopicOf(const std::string& ros2_or_dds);
std::string Ros2TypeName(const std::string& dds);
std::string DdsTypeName(const std::string& ros2);  // rdhnet_msgs/msg/T -> ...::dds_::T_

// Sets each node's namespace from its own status topic: rt/<ns>/<name>/status -> "/<ns>".
void SetNamespaces(Discovery& d);

// Discovery kept open: the endpoints known now, read on demand from builtin-topic readers made
// once (local to the participant: reading again announces nothing, so a recorder that looks
// every second for new topics adds no discovery traffic). No ROS 2 graph.
// (Discover reads the same readers, with the ROS 2 graph.)
class DiscoveryWatch {
 public:
  explicit DiscoveryWatch(dds::Participant& p);
  ~DiscoveryWatch();
  DiscoveryWatch(const DiscoveryWatch&) = delete;
  DiscoveryWatch& operator=(const DiscoveryWatch&) = delete;
  std::vector<Endpoint> Endpoints() const;  // other than the participant's own
  // Nodes and endpoints, the nodes named from `graph` (participant key -> its ROS 2 nodes).
  Discovery Read(const std::map<std::string, std::vector<Node>>& graph) const;

 private:
  dds_guid_t self_;
  dds_entity_t parts_, pubs_, subs_;
};

// Everything discovered within `wait` seconds (other than `p` itself); with `enough`, as soon as
// the endpoints discovered satisfy it.
Discovery Discover(dds::Participant& p, double wait,
                   const std::function<bool(const std::vector<Endpoint>&)>& enough = {});

}  // namespace rdh::nodes::inspect
