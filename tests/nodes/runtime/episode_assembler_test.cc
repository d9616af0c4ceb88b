// The learner's reassembly of transitions into episodes, without a network.
#include "nodes/runtime/episode_assembler.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>
#include <vector>

#include "nodes/dds/dds.h"

namespace rdh::nodes {
namespace {

// Two agents, three entities, episodes of 3 steps (4 slots).
learner::EpisodeSpec Spec() {
  learner::EpisodeSpec s;
  s.num_agents = 2;
  s.episode_limit = 3;
  s.state_dim = 5;
  s.num_entities = 3;
  s.flat_dim = 4;
  return s;
}

// A well-formed slot whose values encode (episode, step), with storage of its own.
struct Slot {
  std::vector<float> state, pos, vel, own_vel, own_pos, flat, actions;
  std::vector<uint64_t> versions;
  std::vector<uint8_t> missed;
  msg::Transition m{};

  Slot(uint32_t episode, uint32_t step, const learner::EpisodeSpec& s = Spec()) {
    const float v = static_cast<float>(episode * 100 + step);
    const int n = s.num_agents, e = s.num_entities;
    state.assign(s.state_dim, v), pos.assign(n * e * 2, v), vel.assign(n * e * 2, -v);
    own_vel.assign(n * 2, v), own_pos.assign(n * 2, v), flat.assign(n * s.flat_dim, v);
    m.episode = episode;
    m.step = step;
    m.last = step == static_cast<uint32_t>(s.episode_limit);
    if (!m.last) {
      actions.assign(n * 2, 0.5f * v);
      versions = {7, 5};
      missed = {0, 0};
      m.reward = -v;
    }
    Bind();
  }
  void Bind() {
    dds::Borrow(m.state, state), dds::Borrow(m.entity_pos, pos), dds::Borrow(m.entity_vel, vel);
    dds::Borrow(m.own_vel, own_vel), dds::Borrow(m.own_pos, own_pos), dds::Borrow(m.flat, flat);
    dds::Borrow(m.actions, actions), dds::Borrow(m.versions, versions);
    dds::Borrow(m.missed, missed);
  }
};

TEST(EpisodeAssemblerTest, SlotsInAnyOrderMakeOneEpisode) {
  EpisodeAssembler a(Spec());
  const std::vector<uint32_t> order = {2, 0, 3, 1};
  std::optional<EpisodeAssembler::Complete> done;
  for (size_t i = 0; i < order.size(); ++i) {
    Slot s(4, order[i]);
    done = a.Add(s.m);
    EXPECT_EQ(done.has_value(), i + 1 == order.size()) << "slot " << order[i];
  }
  ASSERT_TRUE(done);
  EXPECT_EQ(done->episode, 4u);
  const learner::EpisodeBatch& d = done->data;
  for (int t = 0; t <= 3; ++t) {
    EXPECT_FLOAT_EQ(d.state[0][t][0].item<float>(), 400.0f + t);
    EXPECT_FLOAT_EQ(d.entity_vel[0][t][1][2][1].item<float>(), -(400.0f + t));
  }
  for (int t = 0; t < 3; ++t) {
    EXPECT_FLOAT_EQ(d.reward[0][t].item<float>(), -(400.0f + t));
    EXPECT_FLOAT_EQ(d.actions[0][t][1][0].item<float>(), 0.5f * (400.0f + t));
    EXPECT_EQ(d.filled[0][t].item<float>(), 1.0f);
    EXPECT_EQ(d.version[0][t].item<int64_t>(), 5);  // the older of the two agents' weights
  }
  EXPECT_EQ(a.slots(), 3u);
  EXPECT_EQ(a.pending(), 0u);
  EXPECT_EQ(a.rejected(), 0u);
}

TEST(EpisodeAssemblerTest, AMissedAgentsVersionDoesNotCount) {
  EpisodeAssembler a(Spec());
  std::optional<EpisodeAssembler::Complete> done;
  for (uint32_t t = 0; t <= 3; ++t) {
    Slot s(0, t);
    if (!s.m.last) s.missed = {0, 1};  // agent 1 (version 5) missed: the step used version 7
    s.Bind();
    done = a.Add(s.m);
  }
  ASSERT_TRUE(done);
  EXPECT_EQ(done->data.version[0][0].item<int64_t>(), 7);
}

TEST(EpisodeAssemblerTest, ARepeatedSlotCompletesNothingTwice) {
  EpisodeAssembler a(Spec());
  for (uint32_t t : {0u, 0u, 1u, 2u}) EXPECT_FALSE(a.Add(Slot(1, t).m));
  EXPECT_TRUE(a.Add(Slot(1, 3).m));
  EXPECT_EQ(a.replaced(), 1u);
}

// A restarted simulator goes on from the learner's last episode id (SimNode::Run), so it reuses
// an id the lost one left unfinished: the new episode completes at its own last slot, with
// nothing of the old one left in it. The lost one's steps are counted as played again.
TEST(EpisodeAssemblerTest, AReusedIdIsFilledAgainByTheNewEpisode) {
  EpisodeAssembler a(Spec());
  for (uint32_t t : {0u, 1u}) {
    Slot lost(9, t);  // values 900 + t
    lost.m.episode = 5;
    EXPECT_FALSE(a.Add(lost.m));
  }
  std::optional<EpisodeAssembler::Complete> done;
  for (uint32_t t = 0; t <= 3; ++t) {
    done = a.Add(Slot(5, t).m);
    EXPECT_EQ(done.has_value(), t == 3) << "slot " << t;
  }
  ASSERT_TRUE(done);
  for (int t = 0; t <= 3; ++t) EXPECT_FLOAT_EQ(done->data.state[0][t][0].item<float>(), 500.0f + t);
  for (int t = 0; t < 3; ++t) {
    EXPECT_FLOAT_EQ(done->data.reward[0][t].item<float>(), -(500.0f + t));
    EXPECT_FLOAT_EQ(done->data.actions[0][t][0][0].item<float>(), 0.5f * (500.0f + t));
  }
  EXPECT_EQ(a.pending(), 0u);
  EXPECT_EQ(a.replaced(), 2u);
  EXPECT_EQ(a.slots(), 5u);  // 2 lost + 3 of the new episode; its last observation is no step
}

// The simulator sends a restarted learner the episodes it had not acknowledged; a copy may also
// reach a learner that has completed the episode meanwhile, in the same batch of samples. Each
// episode is accepted once; the copies' slots are counted, and a resumed learner's last accepted
// episode (SetLastComplete) counts as completed.
TEST(EpisodeAssemblerTest, ACopyOfACompletedEpisodeIsIgnoredAndCounted) {
  EpisodeAssembler a(Spec());
  a.SetLastComplete(3);
  for (uint32_t t = 0; t <= 3; ++t) EXPECT_FALSE(a.Add(Slot(3, t).m)) << "slot " << t;
  EXPECT_EQ(a.duplicates(), 4u);
  std::optional<EpisodeAssembler::Complete> done;
  for (uint32_t t = 0; t <= 3; ++t) done = a.Add(Slot(4, t).m);
  ASSERT_TRUE(done);
  for (uint32_t t = 0; t <= 3; ++t) EXPECT_FALSE(a.Add(Slot(4, t).m)) << "copy of slot " << t;
  EXPECT_EQ(a.duplicates(), 8u);
  EXPECT_EQ(a.pending(), 0u);  // no second episode 4 begun
  for (uint32_t t = 0; t <= 3; ++t) done = a.Add(Slot(5, t).m);
  EXPECT_TRUE(done);
}

TEST(EpisodeAssemblerTest, RejectsAndCountsMalformedSlotsWithTheReason) {
  EpisodeAssembler a(Spec());
  struct Case {
    const char* why;
    std::function<void(Slot&)> spoil;
  };
  const std::vector<Case> cases = {
      {"step 9 outside the episode", [](Slot& s) { s.m.step = 9; }},
      {"step 3 outside the episode",
       [](Slot& s) {
         s.m.last = false;
         s.m.step = 3;
       }},
      {"state has 4 values, expected 5",
       [](Slot& s) {
         s.state.pop_back();
         s.Bind();
       }},
      {"entity_pos has 13 values, expected 12",
       [](Slot& s) {
         s.pos.push_back(0);
         s.Bind();
       }},
      {"actions has 3 values, expected 4",
       [](Slot& s) {
         s.actions.pop_back();
         s.Bind();
       }},
      {"missed has 1 values, expected 2",
       [](Slot& s) {
         s.missed.pop_back();
         s.Bind();
       }},
      {"a non-finite value", [](Slot& s) { s.flat[2] = NAN; }},
      {"a non-finite value", [](Slot& s) { s.own_vel[0] = INFINITY; }},
      {"a non-finite reward", [](Slot& s) { s.m.reward = NAN; }},
  };
  for (size_t i = 0; i < cases.size(); ++i) {
    Slot s(2, 1);
    cases[i].spoil(s);
    EXPECT_FALSE(a.Add(s.m));
    EXPECT_EQ(a.last_error(), cases[i].why);
    EXPECT_EQ(a.rejected(), i + 1);
  }
  EXPECT_EQ(a.slots(), 0u);
  EXPECT_EQ(a.pending(), 0u);  // nothing of a rejected slot is stored
}

TEST(EpisodeAssemblerTest, DropsOnlyEpisodesThatCanNoLongerComplete) {
  EpisodeAssembler a(Spec());
  for (uint32_t e : {3u, 5u, 6u}) a.Add(Slot(e, 0).m);
  a.Add(Slot(3, 1).m);
  EXPECT_TRUE(a.DropStale(5).empty());  // 3 is two behind the newest: it may still complete
  const std::vector<std::string> drops = a.DropStale(6);
  ASSERT_EQ(drops.size(), 1u);
  EXPECT_EQ(drops[0], "episode 3: 2 of 4 slots arrived");
  EXPECT_EQ(a.dropped(), 1u);
  EXPECT_EQ(a.pending(), 2u);
  // The dropped episode's late slots start it again and never complete it half.
  EXPECT_FALSE(a.Add(Slot(3, 2).m));
  EXPECT_FALSE(a.Add(Slot(3, 3).m));
}

}  // namespace
}  // namespace rdh::nodes
