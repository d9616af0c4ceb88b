// The wire side of an agent's observation and action (nodes/runtime/messages.h): what the
// simulator writes reads back as the same observation, and every kind of bad message is refused
// with its reason.
#include "nodes/runtime/messages.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "nodes/dds/dds.h"

namespace rdh::nodes {
namespace {

struct Fixture {
  sim::Env env{[] {
    sim::EnvConfig c;  // cn3: 2 other agents, 3 landmarks
    c.seed = 7;
    return c;
  }()};
  PolicyLayout layout = MakePolicyLayout(env);
  sim::Observation obs;
  std::vector<msg::ObservedEntity> others;
  msg::Observation m{};
  Fixture() {
    env.Reset();
    env.Observe(1, &obs);
    ToMessage(obs, others);
    m.agent = 1;
    m.own_velocity[0] = static_cast<float>(obs.own_vel.x());
    m.own_velocity[1] = static_cast<float>(obs.own_vel.y());
    dds::Borrow(m.others, others);
  }
};

TEST(RuntimeMessages, AnObservationReadsBackAsWritten) {
  Fixture f;
  ASSERT_EQ(CheckObservation(f.m, 1, f.layout, f.layout.flat_dim), "");
  sim::Observation back;
  std::vector<float> flat(f.layout.flat_dim, -1.0f);
  FromMessage(f.m, back, flat);
  ASSERT_EQ(back.others.size(), f.obs.others.size());
  for (size_t j = 0; j < back.others.size(); ++j) {
    EXPECT_EQ(back.others[j].kind, f.obs.others[j].kind) << j;
    EXPECT_NEAR(back.others[j].pos.x(), f.obs.others[j].pos.x(), 1e-6) << j;  // float on the wire
    EXPECT_NEAR(back.others[j].vel.y(), f.obs.others[j].vel.y(), 1e-6) << j;
  }
  EXPECT_EQ(back.own_pos, sim::Vec2::Zero());  // not sent: zero
  EXPECT_EQ(flat[0], -1.0f);                   // not sent: left as it was
}

TEST(RuntimeMessages, EachBadObservationIsRefusedWithItsReason) {
  {
    Fixture f;
    EXPECT_EQ(CheckObservation(f.m, 0, f.layout, f.layout.flat_dim), "agent 1's observation");
  }
  {
    Fixture f;
    f.m.others._length = 4;
    EXPECT_EQ(CheckObservation(f.m, 1, f.layout, f.layout.flat_dim),
              "4 entities where the task has 5");
  }
  {
    Fixture f;
    std::vector<float> flat(3);
    dds::Borrow(f.m.flat, flat);
    EXPECT_EQ(CheckObservation(f.m, 1, f.layout, 18), "3 flat values where the task has 18");
  }
  {
    Fixture f;
    f.others[2].vx = std::numeric_limits<float>::quiet_NaN();
    EXPECT_EQ(CheckObservation(f.m, 1, f.layout, f.layout.flat_dim), "a value that is not finite");
  }
  {
    Fixture f;
    f.others[0].kind = f.others[4].kind;  // a landmark where the task has the other agent
    EXPECT_EQ(CheckObservation(f.m, 1, f.layout, f.layout.flat_dim),
              "entity 0 of kind 2 where the task has kind 0");
  }
}

TEST(RuntimeMessages, AnActionIsCheckedForItsAgentAndForce) {
  msg::Action a{};
  a.agent = 2;
  a.force[0] = 0.5f;
  EXPECT_EQ(CheckAction(a, 2), "");
  EXPECT_EQ(CheckAction(a, 1), "agent 2's action");
  a.force[1] = std::numeric_limits<float>::infinity();
  EXPECT_EQ(CheckAction(a, 2), "a force that is not finite");
}

}  // namespace
}  // namespace rdh::nodes
