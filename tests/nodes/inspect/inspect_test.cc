// rdh_topic's pieces without a domain: the DDS <-> ROS 2 name mapping, namespaces read from status
// topics, pub's YAML (defaults, refusals naming the field) and echo's printing of it.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <string>

#include "nodes/base/input_error.h"
#include "nodes/inspect/discovery.h"
#include "nodes/inspect/samples.h"

namespace rdh::nodes::inspect {
namespace {

TEST(Names, MapBetweenDdsAndRos2) {
  EXPECT_EQ(Ros2TopicName("rt/lab/agent_0/observation"), "/lab/agent_0/observation");
  EXPECT_EQ(DdsTopicName("/lab/agent_0/observation"), "rt/lab/agent_0/observation");
  EXPECT_EQ(DdsTopicName("rt/world/state"), "rt/world/state");
  EXPECT_EQ(Ros2TypeName("rdhnet_msgs::msg::dds_::Observation_"), "rdhnet_msgs/msg/Observation");
  EXPECT_EQ(Ros2TypeName("SomeVendorType"), "SomeVendorType");
}

TEST(Names, NamespaceComesFromTheNodesOwnStatusTopic) {
  Discovery d;
  for (const char* name : {"agent_0", "sim", "tool"}) {
    Node n;
    n.key = std::string(1, name[0]), n.name = name;
    d.nodes.push_back(n);
  }
  const auto writer = [](std::string key, std::string topic) {
    Endpoint e;
    e.writer = true, e.participant_key = std::move(key), e.topic = std::move(topic);
    return e;
  };
  d.endpoints = {writer("a", "rt/lab/run2/agent_0/action"),
                 writer("a", "rt/lab/run2/agent_0/status"), writer("s", "rt/sim/status"),
                 writer("t", "rt/other/agent_0/status")};
  SetNamespaces(d);
  EXPECT_EQ(d.nodes[0].FullName(), "/lab/run2/agent_0");
  EXPECT_EQ(d.nodes[1].FullName(), "/sim");
  EXPECT_EQ(d.nodes[2].FullName(), "/tool");  // another node's status is not its own
}

TEST(PubYaml, ObservationFieldsAndDefaults) {
  ObservationSample s = ParseObservation(YAML::Load(
      "{agent: 2, step: 3, test: true, own_velocity: [0.5, -1], others: [{kind: 2, x: 0.25}]}"));
  const msg::Observation& m = s.Bind();
  EXPECT_EQ(m.agent, 2u);
  EXPECT_EQ(m.step, 3u);
  EXPECT_EQ(m.episode, 0u);
  EXPECT_TRUE(m.test);
  EXPECT_FLOAT_EQ(m.own_velocity[1], -1.0f);
  ASSERT_EQ(m.others._length, 1u);
  EXPECT_EQ(m.others._buffer[0].kind, 2);
  EXPECT_FLOAT_EQ(m.others._buffer[0].x, 0.25f);
  EXPECT_FLOAT_EQ(m.others._buffer[0].vy, 0.0f);
  EXPECT_EQ(m.own_position._length, 0u);
  // echo prints what pub parsed
  const std::string text =
      KnownTypes().at(dds::MsgType<msg::Observation>::descriptor()->m_typename).print(&m, false);
  EXPECT_NE(text.find("- {kind: 2, x: 0.25, y: 0, vx: 0, vy: 0}"), std::string::npos) << text;
}

TEST(PubYaml, ActionFields) {
  const msg::Action a =
      ParseAction(YAML::Load("{agent: 1, policy_version: 9, force: [0.1, -0.2]}"));
  EXPECT_EQ(a.agent, 1u);
  EXPECT_EQ(a.policy_version, 9u);
  EXPECT_FLOAT_EQ(a.force[1], -0.2f);
}

// The message of the InputError `parse` throws.
template <typename F>
std::string Refusal(F parse) {
  try {
    parse();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(PubYaml, RefusesNamingTheField) {
  EXPECT_NE(Refusal([] {
              ParseObservation(YAML::Load("{agent: 0, speed: 1}"));
            }).find("Observation: unknown field 'speed'"),
            std::string::npos);
  EXPECT_NE(Refusal([] {
              ParseObservation(YAML::Load("{own_velocity: [1, 2, 3]}"));
            }).find("Observation.own_velocity: expected 2 numbers, got 3"),
            std::string::npos);
  EXPECT_NE(Refusal([] {
              ParseObservation(YAML::Load("{others: [{kind: 0, z: 1}]}"));
            }).find("Observation.others[0]: unknown field 'z'"),
            std::string::npos);
  EXPECT_NE(Refusal([] { ParseAction(YAML::Load("{step: -3}")); }).find("Action.step: cannot read"),
            std::string::npos);
  EXPECT_NE(Refusal([] { ParseAction(YAML::Load("[1, 2]")); }).find("Action: expected a mapping"),
            std::string::npos);
}

}  // namespace
}  // namespace rdh::nodes::inspect
