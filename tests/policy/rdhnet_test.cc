#include "policy/rdhnet.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <numbers>

#include "policy/hpn.h"
#include "policy/mlp.h"
#include "tests/policy/worlds.h"

namespace rdh::policy {
namespace {

using rdh::testing::AllAgents;
using rdh::testing::RandomWorld;
using rdh::testing::Tasks;
using rdh::testing::Transformed;

constexpr int kWorldsPerTask = 25;

RdhNet MakeNet(const sim::Env& env, ReferenceMode refs, int k, bool compat = false) {
  RdhNetConfig c;
  c.entity_classes = nodes::MakePolicyLayout(env).entity_classes;
  c.references = refs;
  c.num_references = k;
  c.authors_compat = compat;
  return RdhNet(c);
}

torch::Tensor RandomActions(int64_t rows, uint64_t seed) {
  torch::manual_seed(seed);
  return torch::rand({rows, 2}) * 2 - 1;
}

torch::Tensor RotateActions(const torch::Tensor& a, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return torch::stack({c * a.select(1, 0) - s * a.select(1, 1), s * a.select(1, 0) + c * a.select(1, 1)}, 1);
}

// Q of every agent in `env` for `actions`, with the references drawn from `seed`.
torch::Tensor Q(UtilityNet& net, RdhNet* rdh, const sim::Env& env, const torch::Tensor& actions,
                uint64_t seed = 5) {
  torch::NoGradGuard no_grad;
  if (rdh) (*rdh)->generator().set_current_seed(seed);
  return net.Forward(AllAgents(env), actions);
}

// The largest difference relative to the batch's scale of Q.
double MaxRelativeDiff(const torch::Tensor& a, const torch::Tensor& b) {
  const double scale = std::max(a.abs().max().item<double>(), b.abs().max().item<double>());
  return (a - b).abs().max().item<double>() / std::max(scale, 1e-12);
}

struct RefCase {
  const char* name;
  ReferenceMode mode;
  int k;
};
const RefCase kRefCases[] = {{"all", ReferenceMode::kAll, 0},
                             {"nearest3", ReferenceMode::kNearest, 3},
                             {"nearest1", ReferenceMode::kNearest, 1},
                             {"random3", ReferenceMode::kRandom, 3},
                             {"random1", ReferenceMode::kRandom, 1}};

// The largest relative change of Q over random worlds of every task when the world (and the
// action) is rotated by a random angle and translated.
double WorstRotationChange(const RefCase& r, bool compat) {
  double worst = 0;
  sim::Rng angles(123);
  for (const auto& task : Tasks()) {
    for (int w = 0; w < kWorldsPerTask; ++w) {
      const sim::Env env = RandomWorld(task.scenario, task.agents, 1000 + w);
      RdhNet net = MakeNet(env, r.mode, std::max(r.k, 1), compat);
      const double angle = angles.Uniform(0, 2 * std::numbers::pi);
      const sim::Vec2 shift(angles.Uniform(-3, 3), angles.Uniform(-3, 3));
      const sim::Env turned = Transformed(env, angle, shift);
      const torch::Tensor a = RandomActions(env.num_agents(), w);
      worst = std::max(worst, MaxRelativeDiff(Q(*net, &net, env, a),
                                              Q(*net, &net, turned, RotateActions(a, angle))));
    }
  }
  return worst;
}

TEST(RdhNetTest, RotationAndTranslationLeaveQUnchangedForEveryReferenceChoice) {
  for (const RefCase& r : kRefCases) {
    EXPECT_LT(WorstRotationChange(r, /*compat=*/false), 1e-5) << r.name;
  }
}

TEST(RdhNetTest, AuthorsCompatModeIsNotExactlyRotationInvariant) {
  // Their raw relative velocity is expressed in world axes.
  EXPECT_GT(WorstRotationChange(kRefCases[0], /*compat=*/true), 1e-3);
}

TEST(RdhNetTest, InvarianceIsExactInDoublePrecision) {
  const sim::Env env = RandomWorld("predator_prey", 3, 77);
  RdhNet net = MakeNet(env, ReferenceMode::kAll, 1);
  net->to(torch::kFloat64);
  torch::NoGradGuard no_grad;
  const double angle = 2.2;
  const torch::Tensor a = RandomActions(3, 1).to(torch::kFloat64);
  const torch::Tensor q = net->Forward(AllAgents(env, torch::kFloat64), a);
  const torch::Tensor qr = net->Forward(
      AllAgents(Transformed(env, angle, sim::Vec2(1, 2)), torch::kFloat64), RotateActions(a, angle));
  EXPECT_LT(MaxRelativeDiff(q, qr), 1e-12);
}

TEST(RdhNetTest, TranslationAloneLeavesQUnchanged) {
  const sim::Env env = RandomWorld("navigation", 5, 8);
  RdhNet net = MakeNet(env, ReferenceMode::kNearest, 3);
  const torch::Tensor a = RandomActions(5, 2);
  EXPECT_LT(MaxRelativeDiff(Q(*net, &net, env, a),
                            Q(*net, &net, Transformed(env, 0.0, sim::Vec2(50, -20)), a)),
            1e-5);
}

// Permutes the entities of the class whose entities span [begin, end) in every row.
ObsBatch PermuteRange(const ObsBatch& obs, int64_t begin, int64_t end) {
  std::vector<int64_t> order(obs.entity_pos.size(1));
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int64_t>(i);
  std::reverse(order.begin() + begin, order.begin() + end);
  const torch::Tensor idx = torch::tensor(order);
  ObsBatch p = obs;
  p.entity_pos = obs.entity_pos.index_select(1, idx);
  p.entity_vel = obs.entity_vel.index_select(1, idx);
  return p;
}

TEST(RdhNetTest, PermutingEntitiesOfAClassLeavesQUnchanged) {
  for (const auto& task : Tasks()) {
    for (int w = 0; w < 10; ++w) {
      const sim::Env env = RandomWorld(task.scenario, task.agents, 50 + w);
      const auto layout = nodes::MakePolicyLayout(env);
      for (auto mode : {ReferenceMode::kAll, ReferenceMode::kNearest}) {
        RdhNet net = MakeNet(env, mode, 2);
        torch::NoGradGuard no_grad;
        const ObsBatch obs = AllAgents(env);
        const torch::Tensor a = RandomActions(env.num_agents(), w);
        const torch::Tensor q = net->Forward(obs, a);
        for (int c = 0; c < static_cast<int>(layout.class_kinds.size()); ++c) {
          int64_t begin = -1, end = -1;
          for (int j = 0; j < layout.num_entities; ++j) {
            if (layout.entity_classes[j] != c) continue;
            if (begin < 0) begin = j;
            end = j + 1;
          }
          EXPECT_LT(MaxRelativeDiff(q, net->Forward(PermuteRange(obs, begin, end), a)), 1e-5)
              << task.name << " class " << c;
        }
      }
    }
  }
}

TEST(BaselineTest, MlpUtilityIsNotRotationInvariant) {
  int changed = 0, worlds = 0;
  for (const auto& task : Tasks()) {
    for (int w = 0; w < 10; ++w, ++worlds) {
      const sim::Env env = RandomWorld(task.scenario, task.agents, 300 + w);
      MlpUtility mlp(MlpUtilityConfig{.obs_dim = env.flat_obs_dim(), .num_agents = task.agents});
      const torch::Tensor a = RandomActions(env.num_agents(), w);
      const double diff = MaxRelativeDiff(
          Q(*mlp, nullptr, env, a), Q(*mlp, nullptr, Transformed(env, 1.0, sim::Vec2(0.5, 0)),
                                      RotateActions(a, 1.0)));
      changed += diff > 1e-3;
    }
  }
  EXPECT_GT(changed, worlds * 9 / 10);
}

TEST(BaselineTest, HpnIsPermutationInvariantButNotRotationInvariant) {
  const sim::Env env = RandomWorld("predator_prey", 6, 4);
  const auto layout = nodes::MakePolicyLayout(env);
  HpnUtility hpn(HpnConfig{.entity_classes = layout.entity_classes, .class_dims = layout.class_dims});
  torch::NoGradGuard no_grad;
  const ObsBatch obs = AllAgents(env);
  const torch::Tensor a = RandomActions(6, 3);
  const torch::Tensor q = hpn->Forward(obs, a);
  EXPECT_LT(MaxRelativeDiff(q, hpn->Forward(PermuteRange(obs, 0, 5), a)), 1e-5);  // allies
  EXPECT_GT(MaxRelativeDiff(q, hpn->Forward(AllAgents(Transformed(env, 1.0, sim::Vec2::Zero())),
                                            RotateActions(a, 1.0))),
            1e-3);
}

TEST(RdhNetTest, SplitEvaluationEqualsTheFullForwardPass) {
  const sim::Env env = RandomWorld("navigation", 3, 9);
  for (auto mode : {ReferenceMode::kAll, ReferenceMode::kNearest, ReferenceMode::kRandom}) {
    RdhNet net = MakeNet(env, mode, 3);
    net->to(torch::kFloat64);
    torch::NoGradGuard no_grad;
    const ObsBatch obs = AllAgents(env, torch::kFloat64);
    const torch::Tensor cands = (torch::rand({3, 16, 2}) * 2 - 1).to(torch::kFloat64);
    net->generator().set_current_seed(4);
    const torch::Tensor split = net->Evaluate(net->Encode(obs), cands);  // [3, 16]
    net->generator().set_current_seed(4);
    const torch::Tensor naive = net->ForwardPerCandidate(obs, cands);
    EXPECT_LT(MaxRelativeDiff(split, naive), 1e-10) << ReferenceModeName(mode);
    for (int s = 0; s < 16; s += 5) {
      net->generator().set_current_seed(4);
      const torch::Tensor one = net->Forward(obs, cands.select(1, s));
      EXPECT_LT(MaxRelativeDiff(one, split.select(1, s)), 1e-12);
    }
  }
}

TEST(RdhNetTest, ABatchEqualsItsRowsAndMaskedEntitiesAreIgnored) {
  const sim::Env env = RandomWorld("predator_prey", 3, 12);
  RdhNet net = MakeNet(env, ReferenceMode::kAll, 1);
  torch::NoGradGuard no_grad;
  ObsBatch obs = AllAgents(env);
  const torch::Tensor a = RandomActions(3, 5);
  const torch::Tensor whole = net->Forward(obs, a);
  for (int64_t r = 0; r < 3; ++r) {
    const torch::Tensor row = torch::tensor({r});
    EXPECT_NEAR(net->Forward(obs.Index(row), a.index_select(0, row)).item<float>(),
                whole[r].item<float>(), 1e-5);
  }
  // Mask entity 4 (an obstacle): whatever it holds, Q is the same; and it changes Q unmasked.
  obs.entity_mask = torch::ones({3, 5});
  obs.entity_mask.select(1, 4).fill_(0);
  const torch::Tensor masked = net->Forward(obs, a);
  ObsBatch moved = obs;
  moved.entity_pos = obs.entity_pos.clone();
  moved.entity_pos.select(1, 4).add_(3.0);
  moved.entity_vel = obs.entity_vel.clone();
  moved.entity_vel.select(1, 4).add_(1.0);
  EXPECT_LT(MaxRelativeDiff(masked, net->Forward(moved, a)), 1e-6);
  EXPECT_GT(MaxRelativeDiff(masked, whole), 1e-4);
}

int64_t Count(torch::nn::Module& m) {
  int64_t n = 0;
  for (const auto& p : m.parameters()) n += p.numel();
  return n;
}

TEST(ParameterCountTest, MatchesTheAuthorsStructure) {
  // pp3 ego view: 2 allies, 1 prey, 2 obstacles -> three hypernetworks. The authors' 506,113
  // includes an unused Linear(4, 64) (320 parameters) that this build does not create.
  RdhNetConfig c;
  c.entity_classes = {0, 0, 1, 2, 2};
  RdhNet rdh(c);
  EXPECT_EQ(Count(*rdh), 506113 - 320);
  // HPN: cn3 has allies (4 features) and landmarks (2); pp3 allies, prey and obstacles.
  HpnUtility hpn_cn3(HpnConfig{.entity_classes = {0, 0, 1, 1, 1}, .class_dims = {4, 2}});
  EXPECT_EQ(Count(*hpn_cn3), 138561);
  HpnUtility hpn_pp3(HpnConfig{.entity_classes = {0, 0, 1, 2, 2}, .class_dims = {4, 4, 2}});
  EXPECT_EQ(Count(*hpn_pp3), 222081);
}

TEST(RdhNetTest, RejectsBadConfigsAndInputs) {
  RdhNetConfig c;
  try {
    RdhNet net(c);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "RdhNetConfig.entity_classes must not be empty, got []");
  }
  c.entity_classes = {1, 0};
  EXPECT_THROW(RdhNet{c}, std::invalid_argument);
  c.entity_classes = {0, 1};
  RdhNet net(c);
  ObsBatch wrong;
  wrong.entity_pos = torch::zeros({2, 3, 2});
  wrong.entity_vel = torch::zeros({2, 3, 2});
  EXPECT_THROW(net->Encode(wrong), std::invalid_argument);
}

}  // namespace
}  // namespace rdh::policy

namespace rdh::policy {
namespace {

TEST(BaselineTest, ActorIsBoundedAndCriticsHaveTheirInputs) {
  torch::manual_seed(4);
  Actor actor(ActorConfig{.obs_dim = 18, .num_agents = 3});
  ObsBatch obs;
  obs.flat = torch::randn({16, 18}) * 10;
  obs.agent_id = torch::arange(16) % 3;
  const torch::Tensor mu = actor->forward(obs);
  EXPECT_EQ(mu.sizes(), (std::vector<int64_t>{16, 2}));
  EXPECT_LT(mu.abs().max().item<float>(), 1.0f);
  // The per-agent critic is the MLP utility without the agent id: Q(obs, action).
  MlpUtility critic(MlpUtilityConfig{.obs_dim = 18, .num_agents = 0});
  EXPECT_EQ(critic->Forward(obs, mu).sizes(), (std::vector<int64_t>{16}));
  // MADDPG's critic sees every agent's action: changing agent 2's alone changes Q.
  CentralCritic central(54, 3);
  const torch::Tensor state = torch::randn({8, 54});
  torch::Tensor actions = torch::rand({8, 3, 2}) * 2 - 1;
  const torch::Tensor q = central->forward(state, actions);
  actions.select(1, 2).mul_(-1);
  EXPECT_GT((q - central->forward(state, actions)).abs().min().item<float>(), 0.0f);
}

}  // namespace
}  // namespace rdh::policy
