// The run's topic names follow ROS 2's mapping, and names Cyclone would refuse are refused first.
#include "nodes/dds/topics.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace rdh::nodes {
namespace {

TEST(TopicsTest, FollowTheRos2Mapping) {
  EXPECT_EQ(Topics{""}.Observation(0), "rt/agent_0/observation");
  EXPECT_EQ(Topics{""}.Weights(), "rt/learner/policy_weights");
  EXPECT_EQ(Topics{"lab/run2"}.Action(3), "rt/lab/run2/agent_3/action");
  EXPECT_EQ(Topics{""}.Status("sim"), "rt/sim/status");
}

TEST(TopicsTest, RefuseWhatCycloneRejects) {
  EXPECT_THROW(TopicName("a-b", "x"), std::invalid_argument);
  EXPECT_THROW(TopicName("", "x/"), std::invalid_argument);
  EXPECT_THROW(TopicName("a//b", "x"), std::invalid_argument);
  EXPECT_THROW(TopicName("a", "x y"), std::invalid_argument);
  EXPECT_EQ(TopicName("a/b_2", "x"), "rt/a/b_2/x");
}

}  // namespace
}  // namespace rdh::nodes
