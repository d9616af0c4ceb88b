// The ROS 2 graph: a participant that announces a node publishes ros_discovery_info as rmw does
// (its own GUID, the node's namespace and name, its endpoints' GUIDs, again when one is added),
// and discovery reads it back into ROS 2 nodes that own exactly those endpoints.
#include <dds/dds.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "nodes/dds/dds.h"
#include "nodes/inspect/discovery.h"

namespace rdh::nodes::inspect {
namespace {

std::string Guid(dds_entity_t e) {
  dds_guid_t g;
  EXPECT_EQ(dds_get_guid(e, &g), DDS_RETCODE_OK);
  return std::string(reinterpret_cast<const char*>(g.v), 16);
}
std::string Gid(const msg::Gid& g) {
  return std::string(reinterpret_cast<const char*>(g.data), 16);
}

struct Seen {
  std::string ns, name;
  std::vector<std::string> readers, writers;
};

// The newest ros_discovery_info sample of participant `of` that lists `writers` writers.
std::optional<Seen> WaitForGraph(const dds::Reader<msg::ParticipantEntitiesInfo>& reader,
                                 const std::string& of, size_t writers) {
  std::optional<Seen> seen;
  for (int i = 0; i < 500 && !(seen && seen->writers.size() == writers); ++i) {
    reader.Take([&](const msg::ParticipantEntitiesInfo& m) {
      if (Gid(m.gid) != of || m.node_entities_info_seq._length != 1) return;
      const msg::NodeEntitiesInfo& n = m.node_entities_info_seq._buffer[0];
      Seen s{n.node_namespace, n.node_name, {}, {}};
      for (const msg::Gid& g : dds::View(n.reader_gid_seq)) s.readers.push_back(Gid(g));
      for (const msg::Gid& g : dds::View(n.writer_gid_seq)) s.writers.push_back(Gid(g));
      seen = s;
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return seen;
}

TEST(RosGraphTest, AnnouncedNodeListsItsEndpointsAsRmwDoes) {
  const uint32_t domain = 140 + static_cast<uint32_t>(getpid() % 40);
  dds::Participant node("graph_test_node", domain), tool("graph_test_tool", domain);
  const std::string base = "rt/graph_test_" + std::to_string(getpid());
  const dds::Reader<msg::Action> actions(node, base + "/action", dds::Profile::kLockstep);
  const dds::Writer<msg::NodeStatus> status(node, base + "/status", dds::Profile::kLatched);
  node.AnnounceNode("/rdh/graph_test", "agent_7");
  const dds::Reader<msg::ParticipantEntitiesInfo> graph(tool, dds::kRosDiscoveryTopic,
                                                        dds::Profile::kRosGraph);

  // Transient-local: the tool that joined after the announcement still gets it.
  std::optional<Seen> seen = WaitForGraph(graph, Guid(node.handle()), 1);
  ASSERT_TRUE(seen) << "no ros_discovery_info from the announced participant";
  EXPECT_EQ(seen->ns, "/rdh/graph_test");
  EXPECT_EQ(seen->name, "agent_7");
  EXPECT_EQ(seen->readers, std::vector<std::string>{Guid(actions.handle())});
  EXPECT_EQ(seen->writers, std::vector<std::string>{Guid(status.handle())});

  // An endpoint created later (an agent's action writer, once it holds weights) is announced.
  const dds::Writer<msg::Action> later(node, base + "/later", dds::Profile::kLockstep);
  seen = WaitForGraph(graph, Guid(node.handle()), 2);
  ASSERT_TRUE(seen && seen->writers.size() == 2) << "the new writer was not announced";
  EXPECT_EQ(seen->writers[1], Guid(later.handle()));

  // Discovery turns it into a ROS 2 node owning exactly those three endpoints.
  const Discovery d = Discover(tool, 1.5);
  const auto it = std::find_if(d.nodes.begin(), d.nodes.end(),
                               [](const Node& n) { return n.name == "agent_7"; });
  ASSERT_NE(it, d.nodes.end()) << "discovery shows no node agent_7";
  EXPECT_TRUE(it->announced);
  EXPECT_EQ(it->FullName(), "/rdh/graph_test/agent_7");
  int owned = 0;
  for (const Endpoint& e : d.endpoints) {
    if (!it->Owns(e)) continue;
    ++owned;
    EXPECT_EQ(e.topic.rfind(base, 0), 0u) << "owns " << e.topic;
  }
  EXPECT_EQ(owned, 3) << "its two writers and one reader, not the ros_discovery_info writer";
}

TEST(RosGraphTest, ParticipantWithoutAnnouncementStaysAParticipantNode) {
  const uint32_t domain = 140 + static_cast<uint32_t>((getpid() + 20) % 40);
  dds::Participant plain("graph_test_plain", domain), tool("graph_test_tool2", domain);
  const dds::Writer<msg::NodeStatus> status(
      plain, "rt/lab_" + std::to_string(getpid()) + "/graph_test_plain/status",
      dds::Profile::kLatched);
  const Discovery d = Discover(tool, 1.0);
  const auto it = std::find_if(d.nodes.begin(), d.nodes.end(),
                               [](const Node& n) { return n.name == "graph_test_plain"; });
  ASSERT_NE(it, d.nodes.end());
  EXPECT_FALSE(it->announced);
  EXPECT_EQ(it->FullName(), "/lab_" + std::to_string(getpid()) + "/graph_test_plain")
      << "named from its status topic, as before";
}

TEST(RosGraphTest, NodeNamesAreBounded) {
  const uint32_t domain = 140 + static_cast<uint32_t>((getpid() + 10) % 40);
  dds::Participant p("graph_test_bounds", domain);
  EXPECT_THROW(p.AnnounceNode("", "sim"), std::invalid_argument);
  EXPECT_THROW(p.AnnounceNode("/rdh", std::string(257, 'a')), std::invalid_argument);
}

}  // namespace
}  // namespace rdh::nodes::inspect
