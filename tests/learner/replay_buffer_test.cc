#include "learner/replay_buffer.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <set>

namespace rdh::learner {
namespace {

const EpisodeSpec kSpec{2, 4, 6, 3, 3, 2};

EpisodeBatch Marked(float marker) {
  EpisodeBatch e = EpisodeBatch::Zeros(kSpec, 1);
  e.state.fill_(marker);
  e.reward.fill_(marker);
  e.entity_pos.fill_(marker);
  e.filled.fill_(1);
  return e;
}

TEST(ReplayBufferTest, WrapsAroundOverwritingTheOldest) {
  ReplayBuffer buf(kSpec, 3, 0);
  for (int i = 0; i < 5; ++i) buf.Add(Marked(static_cast<float>(i)));
  EXPECT_EQ(buf.size(), 3);
  EXPECT_EQ(buf.episodes_added(), 5);
  // Slots 0, 1, 2 now hold episodes 3, 4, 2.
  EXPECT_EQ(buf.Slot(0).reward[0][0].item<float>(), 3.0f);
  EXPECT_EQ(buf.Slot(1).reward[0][0].item<float>(), 4.0f);
  EXPECT_EQ(buf.Slot(2).reward[0][0].item<float>(), 2.0f);
}

TEST(ReplayBufferTest, SamplesDistinctEpisodesUniformly) {
  ReplayBuffer buf(kSpec, 10, 1);
  for (int i = 0; i < 10; ++i) buf.Add(Marked(static_cast<float>(i)));
  std::vector<int> counts(10, 0);
  for (int draw = 0; draw < 2000; ++draw) {
    const EpisodeBatch b = buf.Sample(5);
    std::set<float> seen;
    for (int k = 0; k < 5; ++k) seen.insert(b.reward[k][0].item<float>());
    ASSERT_EQ(seen.size(), 5u) << "drawn with replacement";
    for (float v : seen) ++counts[static_cast<int>(v)];
  }
  for (int c : counts) EXPECT_NEAR(c, 1000, 120);  // each episode in half the draws
  EXPECT_THROW(buf.Sample(11), std::invalid_argument);
}

TEST(ReplayBufferTest, SameSeedSameSamples) {
  ReplayBuffer a(kSpec, 8, 42), b(kSpec, 8, 42), c(kSpec, 8, 43);
  for (int i = 0; i < 8; ++i) {
    a.Add(Marked(static_cast<float>(i)));
    b.Add(Marked(static_cast<float>(i)));
    c.Add(Marked(static_cast<float>(i)));
  }
  bool differs = false;
  for (int k = 0; k < 5; ++k) {
    const torch::Tensor ra = a.Sample(4).reward, rb = b.Sample(4).reward, rc = c.Sample(4).reward;
    EXPECT_TRUE(torch::equal(ra, rb));
    differs |= !torch::equal(ra, rc);
  }
  EXPECT_TRUE(differs);
}

TEST(ReplayBufferTest, RejectsEpisodesOfAnotherShape) {
  ReplayBuffer buf(kSpec, 4, 0);
  EpisodeBatch wrong = Marked(1);
  wrong.state = torch::zeros({1, 5, 7});
  try {
    buf.Add(wrong);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "ReplayBuffer::Add episode.state must be [1, [5, 6]], got [1, 5, 7]");
  }
}

TEST(ReplayBufferTest, SaveAndLoadRestoreContentAndSampling) {
  ReplayBuffer a(kSpec, 6, 9);
  for (int i = 0; i < 4; ++i) a.Add(Marked(static_cast<float>(i)));
  a.Sample(2);
  torch::serialize::OutputArchive out;
  a.Save(out);
  std::ostringstream bytes;
  out.save_to(bytes);
  ReplayBuffer b(kSpec, 6, 0);
  torch::serialize::InputArchive in;
  std::istringstream read(bytes.str());
  in.load_from(read);
  b.Load(in);
  EXPECT_EQ(b.size(), 4);
  EXPECT_TRUE(torch::equal(a.Sample(3).state, b.Sample(3).state));
  a.Add(Marked(9));
  b.Add(Marked(9));
  EXPECT_TRUE(torch::equal(a.Slot(4).state, b.Slot(4).state));
}

}  // namespace
}  // namespace rdh::learner
