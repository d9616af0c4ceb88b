#include "learner/comix.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "policy/hpn.h"
#include "policy/mlp.h"
#include "policy/rdhnet.h"

namespace rdh::learner {
namespace {

// Q(o, a) = w * o.flat[0], the same for every action: the max over actions is exact.
class LinearUtility : public policy::UtilityNet {
 public:
  LinearUtility() { w_ = register_parameter("w", torch::full({1}, 2.0)); }
  policy::Encoding Encode(const policy::ObsBatch& obs) override {
    policy::Encoding e;
    e.hidden = (obs.flat.select(1, 0) * w_).view({-1, 1, 1});
    return e;
  }
  torch::Tensor Evaluate(const policy::Encoding& e, const torch::Tensor& actions) override {
    return e.hidden.view({-1, 1}).expand({-1, actions.size(1)}) + 0 * actions.sum(-1);
  }
  std::string Architecture() const override { return "linear"; }
  torch::Tensor w_;
};

const EpisodeSpec kTiny{2, 3, 4, 1, 1, 2};  // 2 agents, 3 steps, state 4, 1 entity, flat 1

EpisodeBatch TinyBatch() {
  EpisodeBatch b = EpisodeBatch::Zeros(kTiny, 1);
  // flat[0] of agent i at slot t = t + 0.5 * i  ->  Q_i = 2 * (t + 0.5 i), VDN Qtot = 4t + 1.
  for (int t = 0; t < 4; ++t) {
    for (int i = 0; i < 2; ++i) b.flat[0][t][i][0] = t + 0.5 * i;
  }
  b.reward[0] = torch::tensor({1.0, -2.0, 7.0});
  b.terminal[0] = torch::tensor({0.0, 1.0, 0.0});
  b.filled[0] = torch::tensor({1.0, 1.0, 0.0});  // step 2 is padding
  return b;
}

ComixConfig VdnConfig() {
  ComixConfig c;
  c.mixer = MixerKind::kVdn;
  c.gamma = 0.5;
  c.target_update = TargetUpdate::kHard;
  c.target_update_interval = 1000;
  return c;
}

TEST(ComixTest, TdTargetMatchesAHandComputedExample) {
  Comix comix(
      VdnConfig(), [] { return std::make_shared<LinearUtility>(); }, 2, 4, 0);
  const EpisodeBatch b = TinyBatch();
  // y_0 = 1 + 0.5 * Qtot(slot 1) = 1 + 0.5 * 5 = 3.5; y_1 = -2 (terminal); y_2 = 7 + 0.5 * 13.
  const torch::Tensor y = comix.Targets(b);
  EXPECT_NEAR(y[0][0].item<double>(), 3.5, 1e-6);
  EXPECT_NEAR(y[0][1].item<double>(), -2.0, 1e-6);
  EXPECT_NEAR(y[0][2].item<double>(), 13.5, 1e-6);
  // Qtot(slot 0) = 1, Qtot(slot 1) = 5: loss over the two real steps ((1-3.5)^2 + (5+2)^2) / 2.
  const TrainStats s = comix.Train(b);
  EXPECT_NEAR(s.loss, (6.25 + 49.0) / 2, 1e-5);
  EXPECT_NEAR(s.mean_q, 3.0, 1e-6);
}

TEST(ComixTest, SoftUpdateMovesTargetsByTau) {
  ComixConfig c = VdnConfig();
  c.target_update = TargetUpdate::kSoft;
  c.tau = 0.1;
  Comix comix(
      c, [] { return std::make_shared<LinearUtility>(); }, 2, 4, 0);
  const double before = comix.target_utility().named_parameters()["w"].item<double>();
  comix.Train(TinyBatch());
  const double online = comix.utility().named_parameters()["w"].item<double>();
  ASSERT_NE(online, before);
  EXPECT_NEAR(comix.target_utility().named_parameters()["w"].item<double>(),
              0.9 * before + 0.1 * online, 1e-6);
}

TEST(ComixTest, HardUpdateCopiesEveryIntervalSteps) {
  ComixConfig c = VdnConfig();
  c.target_update_interval = 2;
  Comix comix(
      c, [] { return std::make_shared<LinearUtility>(); }, 2, 4, 0);
  auto target_w = [&] { return comix.target_utility().named_parameters()["w"].item<double>(); };
  auto online_w = [&] { return comix.utility().named_parameters()["w"].item<double>(); };
  const double start = target_w();
  comix.Train(TinyBatch());
  EXPECT_EQ(target_w(), start);
  EXPECT_NE(online_w(), start);
  comix.Train(TinyBatch());
  EXPECT_EQ(target_w(), online_w());
}

EpisodeBatch RandomBatch(const EpisodeSpec& spec, int episodes, uint64_t seed) {
  torch::manual_seed(seed);
  EpisodeBatch b = EpisodeBatch::Zeros(spec, episodes);
  b.state.normal_();
  b.entity_pos.normal_();
  b.entity_vel.normal_();
  b.own_vel.normal_();
  b.own_pos.normal_();
  b.flat.normal_();
  b.actions.uniform_(-1, 1);
  b.reward.normal_();
  b.filled.fill_(1);
  return b;
}

// The RDHNet, MLP and HPN utilities of these tests' EpisodeSpec{3, ., 12, 5, 4, 2} (5 entities
// of two classes, 4 flat values).
UtilityFactory RdhNetWith(policy::ReferenceMode refs, int num_references) {
  policy::RdhNetConfig rc;
  rc.entity_classes = {0, 0, 1, 1, 1};
  rc.references = refs;
  rc.num_references = num_references;
  return [rc] { return std::make_shared<policy::RdhNetImpl>(rc); };
}
std::shared_ptr<policy::UtilityNet> MakeMlp() {
  return std::make_shared<policy::MlpUtilityImpl>(policy::MlpUtilityConfig{4, 3});
}
std::shared_ptr<policy::UtilityNet> MakeHpn() {
  return std::make_shared<policy::HpnUtilityImpl>(
      policy::HpnConfig{.entity_classes = {0, 0, 1, 1, 1}, .class_dims = {4, 2}});
}

TEST(ComixTest, RepeatedStepsOnAFixedBatchReduceTheLoss) {
  const EpisodeSpec spec{3, 5, 12, 5, 4, 2};
  const EpisodeBatch batch = RandomBatch(spec, 4, 3);
  struct Case {
    const char* name;
    UtilityFactory make;
    MixerKind mixer;
  };
  const Case cases[] = {
      {"rdhnet+qmix", RdhNetWith(policy::ReferenceMode::kNearest, 2), MixerKind::kQmix},
      {"mlp+vdn", MakeMlp, MixerKind::kVdn}};
  for (const Case& c : cases) {
    ComixConfig cfg;
    cfg.mixer = c.mixer;
    cfg.lr = 0.003;
    cfg.grad_clip = 10;
    cfg.gamma = 0.0;  // a fixed regression target: the loss must fall
    torch::manual_seed(5);
    Comix comix(cfg, c.make, 3, 12, 1);
    const double first = comix.Train(batch).loss;
    double last = first;
    for (int i = 0; i < 60; ++i) last = comix.Train(batch).loss;
    EXPECT_LT(last, 0.5 * first) << c.name;
  }
}

TEST(ComixTest, FusedTargetsEqualTheLibTorchTargets) {
  // cn3's layout; 600 rows: three blocks of the target CEM, so the threads and the draw order
  // across blocks are exercised. RDHNet with random and with all references, and the MLP
  // (COMIX, COVDN) drawing its candidates in the world frame and in the nearest entity's.
  const EpisodeSpec spec{3, 25, 12, 5, 4, 2};
  const EpisodeBatch batch = RandomBatch(spec, 8, 11);
  const struct {
    const char* name;
    UtilityFactory make;
    bool nearest_frame;
  } cases[] = {{"rdhnet random", RdhNetWith(policy::ReferenceMode::kRandom, 3), false},
               {"rdhnet all", RdhNetWith(policy::ReferenceMode::kAll, 3), false},
               {"mlp", MakeMlp, false},
               {"mlp nearest frame", MakeMlp, true}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    torch::Tensor y[2];
    for (int fused = 0; fused < 2; ++fused) {
      ComixConfig cfg;
      cfg.fused_targets = fused == 1;
      cfg.nearest_frame = c.nearest_frame;
      torch::manual_seed(5);
      Comix comix(cfg, c.make, 3, 12, 1);
      const int threads = at::get_num_threads();
      at::set_num_threads(2);
      y[fused] = comix.Targets(batch);
      at::set_num_threads(threads);
    }
    const double err = (y[1] - y[0]).abs().max().item<double>();
    EXPECT_LT(err, 1e-4 * std::max(1.0, y[0].abs().max().item<double>()));
    EXPECT_GT(y[0].abs().max().item<double>(), 0.0);
  }
}

// With two threads a gradient step runs the fused target CEM (RDHNet's, the MLP's) on a thread of
// its own beside the online forward pass (one intra-op thread), then the backward pass on both;
// HPN's target blocks share the intra-op threads and its forward and backward passes use both.
// Each the same step as on one thread (targets, then forward and backward), within float
// rounding.
TEST(ComixTest, AGradientStepOnTwoThreadsEqualsTheStepOnOne) {
  const EpisodeSpec spec{3, 25, 12, 5, 4, 2};
  const EpisodeBatch batch = RandomBatch(spec, 8, 13);  // 600 rows: three target CEM blocks
  const std::pair<const char*, UtilityFactory> makers[] = {
      {"rdhnet", RdhNetWith(policy::ReferenceMode::kRandom, 3)},
      {"mlp", MakeMlp},
      {"hpn", MakeHpn}};
  for (const auto& [name, make] : makers) {
    SCOPED_TRACE(name);
    TrainStats stats[2];
    std::vector<torch::Tensor> params[2];
    for (int threads = 1; threads <= 2; ++threads) {
      torch::manual_seed(5);
      Comix comix(ComixConfig{}, make, 3, 12, 1);
      const int before = at::get_num_threads();
      at::set_num_threads(threads);
      comix.Train(batch);
      stats[threads - 1] = comix.Train(batch);  // after a soft update: the packed targets repacked
      at::set_num_threads(before);
      EXPECT_EQ(at::get_num_threads(), before);
      for (const auto& p : comix.utility().parameters()) params[threads - 1].push_back(p.clone());
      for (const auto& p : comix.mixer().parameters()) params[threads - 1].push_back(p.clone());
    }
    EXPECT_GT(stats[0].loss, 0.0);
    EXPECT_NEAR(stats[1].loss, stats[0].loss, 1e-4 * stats[0].loss);
    EXPECT_NEAR(stats[1].grad_norm, stats[0].grad_norm, 1e-4 * stats[0].grad_norm);
    EXPECT_NEAR(stats[1].mean_q, stats[0].mean_q, 1e-4 * std::max(1.0, std::abs(stats[0].mean_q)));
    ASSERT_EQ(params[0].size(), params[1].size());
    for (size_t i = 0; i < params[0].size(); ++i) {
      EXPECT_LT((params[0][i] - params[1][i]).abs().max().item<double>(), 1e-5)
          << "parameter " << i;
    }
  }
}

// The target blocks of the MLP (fused and LibTorch) and HPN run on the intra-op threads (each
// block on one). Equal within float rounding, not bit for bit: LibTorch's own intra-op threading
// (the mixer's products) already moves the targets by ~1e-6 between one and two threads with the
// blocks run serially. HPN's hypernetworks keep inference caches the blocks share.
TEST(ComixTest, TargetsOfTheMlpAndHpnAreTheSameOnOneAndTwoThreads) {
  const EpisodeSpec spec{3, 25, 12, 5, 4, 2};
  const EpisodeBatch batch = RandomBatch(spec, 8, 12);  // 600 rows: three CEM blocks
  const struct {
    UtilityFactory make;
    bool fused;
  } cases[] = {{MakeMlp, true}, {MakeMlp, false}, {MakeHpn, true}};
  for (const auto& [make, fused] : cases) {
    torch::Tensor y[2];
    for (int threads = 1; threads <= 2; ++threads) {
      torch::manual_seed(5);
      ComixConfig cfg;
      cfg.fused_targets = fused;
      Comix comix(cfg, make, 3, 12, 1);
      comix.Targets(batch);
      comix.UpdateTargets();  // a soft update: every cache is stale at the next call
      const int before = at::get_num_threads();
      at::set_num_threads(threads);
      y[threads - 1] = comix.Targets(batch);
      at::set_num_threads(before);
    }
    const double scale = y[0].abs().max().item<double>();
    EXPECT_LT((y[0] - y[1]).abs().max().item<double>(), 1e-5 * std::max(1.0, scale));
    EXPECT_GT(scale, 0.0);
  }
}

TEST(ComixTest, RejectsBadConfigs) {
  ComixConfig c;
  c.lr = -1;
  try {
    Comix comix(
        c, [] { return std::make_shared<LinearUtility>(); }, 2, 4, 0);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "ComixConfig.lr must be > 0, got -1");
  }
}

}  // namespace
}  // namespace rdh::learner

namespace rdh::learner {
namespace {

// A contextual bandit through the whole COMIX pipeline: r = -|a - o|^2 with gamma 0. After
// training on diverse actions, the greedy CEM action must land on the observation.
TEST(ComixTest, LearnsTheBestActionOfAContextualBandit) {
  const EpisodeSpec spec{1, 5, 2, 1, 2, 2};
  ComixConfig cfg;
  cfg.mixer = MixerKind::kVdn;
  cfg.gamma = 0.0;
  cfg.lr = 0.003;
  cfg.grad_clip = 10;
  torch::manual_seed(11);
  Comix comix(
      cfg,
      [] {
        return std::make_shared<policy::MlpUtilityImpl>(policy::MlpUtilityConfig{2, 0});
      },
      1, 2, 1);
  for (int step = 0; step < 400; ++step) {
    EpisodeBatch b = EpisodeBatch::Zeros(spec, 32);
    b.flat.uniform_(-0.7, 0.7);
    b.actions.uniform_(-1, 1);
    b.reward = -(b.actions.select(2, 0) - b.flat.narrow(1, 0, 5).select(2, 0)).pow(2).sum(-1);
    b.filled.fill_(1);
    comix.Train(b);
  }
  policy::ObsBatch obs;
  obs.flat = torch::rand({200, 2}) * 1.2 - 0.6;
  policy::Cem cem(policy::CemConfig{}, 3);
  const torch::Tensor a = cem.Greedy(comix.utility(), obs).actions;
  EXPECT_LT((a - obs.flat).norm(2, 1).mean().item<float>(), 0.15);
}

}  // namespace
}  // namespace rdh::learner
