#include "learner/mixer.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

namespace rdh::learner {
namespace {

TEST(MixerTest, QmixIsMonotoneInEveryAgentUtility) {
  for (auto kind : {MixerKind::kQmix, MixerKind::kQmix1}) {
    torch::manual_seed(1);
    auto mixer = MakeMixer(kind, 5, 30);
    const torch::Tensor state = torch::randn({512, 30}) * 3;
    const torch::Tensor q = (torch::randn({512, 5}) * 10).requires_grad_(true);
    mixer->Mix(q, state).sum().backward();
    EXPECT_GE(q.grad().min().item<float>(), 0.0f);
    EXPECT_GT(q.grad().max().item<float>(), 0.0f);
  }
}

TEST(MixerTest, QmixDependsOnTheState) {
  torch::manual_seed(2);
  auto mixer = MakeMixer(MixerKind::kQmix, 3, 8);
  torch::NoGradGuard g;
  const torch::Tensor q = torch::randn({4, 3});
  EXPECT_FALSE(
      torch::allclose(mixer->Mix(q, torch::zeros({4, 8})), mixer->Mix(q, torch::ones({4, 8}))));
}

TEST(MixerTest, VdnIsTheSum) {
  auto vdn = MakeMixer(MixerKind::kVdn, 3, 8);
  const torch::Tensor q = torch::randn({6, 3});
  EXPECT_TRUE(torch::allclose(vdn->Mix(q, torch::randn({6, 8})), q.sum(1)));
  EXPECT_TRUE(vdn->parameters().empty());
}

TEST(MixerTest, ParameterCountsFollowTheSpec) {
  // Two-layer QMIX, state 54, 3 agents, embed 64: w1 (54*64+64 + 64*192+192), b1 (54*64+64),
  // w2 (54*64+64 + 64*64+64), V (54*64+64 + 64+1).
  auto qmix = MakeMixer(MixerKind::kQmix, 3, 54);
  int64_t n = 0;
  for (const auto& p : qmix->parameters()) n += p.numel();
  const int64_t lin = 54 * 64 + 64;
  EXPECT_EQ(n, (lin + 64 * 192 + 192) + lin + (lin + 64 * 64 + 64) + (lin + 65));
}

}  // namespace
}  // namespace rdh::learner
