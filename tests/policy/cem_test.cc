#include "policy/cem.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "policy/rdhnet.h"
#include "tests/policy/worlds.h"

namespace rdh::policy {
namespace {

// q(a) = -|a - target_b|^2 for row b: concave, maximum at target_b (inside the box).
Cem::Objective Bowl(const torch::Tensor& targets) {
  return [targets](const torch::Tensor& a) { return -(a - targets.unsqueeze(1)).pow(2).sum(-1); };
}

TEST(CemTest, FindsTheMaximumOfAConcaveFunction) {
  const torch::Tensor targets =
      torch::tensor({{0.3f, -0.5f}, {-0.8f, 0.1f}, {0.0f, 0.0f}, {0.6f, 0.6f}});
  Cem cem(CemConfig{}, 1);
  const CemResult r = cem.Maximize(Bowl(targets), 4);
  EXPECT_LT((r.actions - targets).norm(2, 1).max().item<float>(), 0.2);
  CemConfig longer;
  longer.iterations = 8;
  Cem precise(longer, 1);
  const CemResult p = precise.Maximize(Bowl(targets), 4);
  EXPECT_LT((p.actions - targets).norm(2, 1).max().item<float>(), 0.03);
  EXPECT_TRUE(torch::allclose(p.q, -(p.actions - targets).pow(2).sum(-1)));
}

TEST(CemTest, RefitsOnTheElitesAndReturnsTheBestOfTheLastIteration) {
  const torch::Tensor targets = torch::tensor({{0.2f, 0.4f}, {-0.3f, -0.9f}});
  CemConfig config;
  config.iterations = 3;
  Cem cem(config, 7);
  std::vector<CemIteration> trace;
  const CemResult r = cem.Maximize(Bowl(targets), 2, {}, &trace);
  ASSERT_EQ(trace.size(), 3u);
  EXPECT_TRUE(torch::equal(trace[0].mean, torch::zeros({2, 2})));
  EXPECT_TRUE(torch::equal(trace[0].std, torch::ones({2, 2})));
  for (size_t it = 0; it < trace.size(); ++it) {
    EXPECT_EQ(trace[it].pre.sizes(), (std::vector<int64_t>{2, 64, 2}));
    EXPECT_TRUE(torch::allclose(trace[it].actions, torch::tanh(trace[it].pre)));
  }
  for (size_t it = 1; it < trace.size(); ++it) {
    for (int64_t b = 0; b < 2; ++b) {
      // The 6 best candidates of the previous iteration, by hand.
      const torch::Tensor order = trace[it - 1].q[b].argsort(0, /*descending=*/true);
      const torch::Tensor elites = trace[it - 1].pre[b].index_select(0, order.narrow(0, 0, 6));
      EXPECT_TRUE(torch::allclose(trace[it].mean[b], elites.mean(0), 1e-5, 1e-6));
      EXPECT_TRUE(torch::allclose(trace[it].std[b], elites.std(0, /*unbiased=*/true), 1e-5, 1e-6));
    }
  }
  const torch::Tensor best = trace.back().q.argmax(1);
  for (int64_t b = 0; b < 2; ++b) {
    EXPECT_TRUE(torch::equal(r.actions[b], trace.back().actions[b][best[b].item<int64_t>()]));
  }
}

TEST(CemTest, SameSeedSameActionsOtherSeedDiffers) {
  const torch::Tensor targets = torch::rand({5, 2}) - 0.5;
  Cem a(CemConfig{}, 3), b(CemConfig{}, 3), c(CemConfig{}, 4);
  const torch::Tensor x = a.Maximize(Bowl(targets), 5).actions;
  EXPECT_TRUE(torch::equal(x, b.Maximize(Bowl(targets), 5).actions));
  EXPECT_FALSE(torch::equal(x, c.Maximize(Bowl(targets), 5).actions));
}

TEST(CemTest, ExplorationAddsGaussianNoiseAndClamps) {
  Cem cem(CemConfig{}, 2);
  const torch::Tensor zeros = torch::zeros({20000, 2});
  const torch::Tensor noisy = cem.Explore(zeros);
  EXPECT_NEAR(noisy.std().item<float>(), 0.1, 0.003);
  EXPECT_NEAR(noisy.mean().item<float>(), 0.0, 0.003);
  const torch::Tensor edge = cem.Explore(torch::ones({1000, 2}) * 0.99);
  EXPECT_LE(edge.max().item<float>(), 1.0f);
  EXPECT_EQ(edge.max().item<float>(), 1.0f);  // some were clamped
  EXPECT_GE(cem.Explore(-torch::ones({1000, 2})).min().item<float>(), -1.0f);
}

TEST(CemTest, DiskSquashStaysInTheUnitDisk) {
  CemConfig config;
  config.squash = CemSquash::kDisk;
  Cem cem(config, 5);
  std::vector<CemIteration> trace;
  cem.Maximize(Bowl(torch::tensor({{3.0f, 3.0f}})), 1, {}, &trace);
  EXPECT_LT(trace[0].actions.norm(2, -1).max().item<float>(), 1.0f);
  EXPECT_GT(trace.back().actions.norm(2, -1).max().item<float>(), 0.9f);  // pushed to the rim
}

TEST(CemTest, RejectsBadConfigs) {
  CemConfig c;
  c.elites = 80;
  try {
    Cem cem(c, 0);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "CemConfig.samples must be >= elites, got 64");
  }
}

// Rotating the world rotates RDHNet's greedy action, given the same draws in an equivariant frame.
TEST(CemTest, GreedyRdhNetActionIsRotationEquivariant) {
  for (auto squash : {CemSquash::kBox, CemSquash::kDisk}) {
    for (const auto& task : rdh::testing::Tasks()) {
      for (int w = 0; w < 5; ++w) {
        const sim::Env env = rdh::testing::RandomWorld(task.scenario, task.agents, 500 + w);
        RdhNetConfig rc;
        rc.entity_classes = nodes::MakePolicyLayout(env).entity_classes;
        rc.references = ReferenceMode::kNearest;
        rc.num_references = 3;
        RdhNet net(rc);
        net->to(torch::kFloat64);
        const double angle = 0.4 + w;
        const ObsBatch obs = rdh::testing::AllAgents(env, torch::kFloat64);
        const ObsBatch turned = rdh::testing::AllAgents(
            rdh::testing::Transformed(env, angle, sim::Vec2(2, -1)), torch::kFloat64);
        CemConfig cc;
        cc.squash = squash;
        Cem a(cc, 11), b(cc, 11);
        const torch::Tensor x = a.Greedy(*net, obs, NearestEntityFrame(obs)).actions;
        const torch::Tensor y = b.Greedy(*net, turned, NearestEntityFrame(turned)).actions;
        const double c = std::cos(angle), s = std::sin(angle);
        const torch::Tensor rx = torch::stack(
            {c * x.select(1, 0) - s * x.select(1, 1), s * x.select(1, 0) + c * x.select(1, 1)}, 1);
        EXPECT_LT((rx - y).abs().max().item<double>(), 1e-9) << task.name << " world " << w;
      }
    }
  }
}

}  // namespace
}  // namespace rdh::policy
