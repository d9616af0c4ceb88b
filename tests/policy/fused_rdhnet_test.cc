#include "policy/fused_rdhnet.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <string>

#include "policy/agent_policy.h"
#include "policy/hpn.h"
#include "tests/policy/worlds.h"

namespace rdh::policy {
namespace {

using rdh::testing::AllAgents;
using rdh::testing::RandomWorld;
using rdh::testing::Tasks;

constexpr int kWorldsPerCase = 6;

struct Variant {
  std::string name;
  ReferenceMode refs;
  int k;
  bool compat;
  StaticVelocity velocity;
  double velocity_scale = 1.0;
};

// Every reference mode, every static-velocity input and the authors' compatibility mode.
std::vector<Variant> Variants() {
  return {
      {"all", ReferenceMode::kAll, 1, false, StaticVelocity::kZero},
      {"nearest3", ReferenceMode::kNearest, 3, false, StaticVelocity::kZero},
      {"nearest1", ReferenceMode::kNearest, 1, false, StaticVelocity::kRelative},
      {"random3", ReferenceMode::kRandom, 3, false, StaticVelocity::kZero},
      {"all_relative", ReferenceMode::kAll, 1, false, StaticVelocity::kRelative},
      {"all_compat", ReferenceMode::kAll, 1, true, StaticVelocity::kZero},
      {"random2_compat", ReferenceMode::kRandom, 2, true, StaticVelocity::kRelative},
      {"nearest2_direction", ReferenceMode::kNearest, 2, false, StaticVelocity::kDirection},
      {"all_relative_x0.25", ReferenceMode::kAll, 1, false, StaticVelocity::kRelative, 0.25},
      {"random2_direction_x2", ReferenceMode::kRandom, 2, false, StaticVelocity::kDirection, 2.0}};
}

RdhNet MakeNet(const sim::Env& env, const Variant& v, uint64_t seed) {
  const nodes::PolicyLayout layout = nodes::MakePolicyLayout(env);
  RdhNetConfig c;
  c.entity_classes = layout.entity_classes;
  for (size_t k = 0; k < layout.class_kinds.size(); ++k) {
    if (layout.class_kinds[k] == sim::EntityKind::kLandmark ||
        layout.class_kinds[k] == sim::EntityKind::kObstacle) {
      c.static_classes.push_back(static_cast<int>(k));
    }
  }
  c.references = v.refs;
  c.num_references = v.k;
  c.authors_compat = v.compat;
  c.static_velocity = v.velocity;
  c.static_velocity_scale = v.velocity_scale;
  c.seed = seed;
  torch::manual_seed(seed);
  RdhNet net(c);
  // Untrained weights give Q near 0; scale the head so scores spread like a trained network's.
  torch::NoGradGuard no_grad;
  for (auto& p : net->named_parameters()) {
    if (p.key().rfind("head2", 0) == 0) p.value().mul_(20.0);
  }
  return net;
}

// |a - b| <= tol * max(1, |b|) everywhere.
void ExpectClose(const torch::Tensor& a, const torch::Tensor& b, double tol,
                 const std::string& what) {
  ASSERT_EQ(a.sizes(), b.sizes()) << what;
  const torch::Tensor bound = tol * b.abs().clamp_min(1.0);
  const torch::Tensor err = (a - b).abs();
  EXPECT_TRUE((err <= bound).all().item<bool>())
      << what << ": max error " << err.max().item<double>() << " at "
      << err.argmax().item<int64_t>();
}

// f(what, obs, net, seed) for every task, network variant and world (world w seeded first + w).
template <typename F>
void ForEveryCase(uint64_t first_seed, F f) {
  for (const auto& task : Tasks()) {
    for (const Variant& v : Variants()) {
      for (int w = 0; w < kWorldsPerCase; ++w) {
        const uint64_t seed = first_seed + w;
        const sim::Env env = RandomWorld(task.scenario, task.agents, seed);
        RdhNet net = MakeNet(env, v, seed);
        f(task.name + " " + v.name + " world " + std::to_string(w), AllAgents(env), net, seed);
      }
    }
  }
}

TEST(FusedRdhNetTest, QEqualsTheLibTorchUtilityForEveryVariant) {
  ForEveryCase(100, [](const std::string& what, const ObsBatch& obs, RdhNet& net, uint64_t seed) {
    FusedRdhNet fast(*net);
    torch::manual_seed(seed);
    const torch::Tensor actions = torch::rand({obs.size(), 17, 2}) * 2 - 1;
    net->generator().set_current_seed(seed);
    const torch::Tensor expected = net->Evaluate(net->Encode(obs), actions);
    net->generator().set_current_seed(seed);
    // Q sums thousands of products in another order (the fold is packed in double): a few float
    // roundings of the head's terms, which are ~20x larger than Q itself here.
    ExpectClose(fast.Q(obs, actions), expected, 3e-5, what);
  });
}

TEST(FusedRdhNetTest, GreedyActionEqualsTheLibTorchCemForEveryVariant) {
  int compared = 0;
  ForEveryCase(200, [&](const std::string& what, const ObsBatch& obs, RdhNet& net, uint64_t seed) {
    for (const CemSquash squash : {CemSquash::kBox, CemSquash::kDisk}) {
      CemConfig cc;
      cc.squash = squash;
      Cem reference(cc, seed), fused(cc, seed);
      FusedRdhNet fast(*net);
      net->generator().set_current_seed(seed);
      const CemResult want = reference.Greedy(*net, obs);
      const torch::Tensor net_next = torch::rand({3}, net->generator());
      net->generator().set_current_seed(seed);
      const CemResult got = fast.Greedy(obs, fused);
      ExpectClose(got.actions, want.actions, 1e-5, what + " actions");
      ExpectClose(got.q, want.q, 3e-5, what + " q");
      // Both consumed the same draws: the next draw of either CEM generator, and of the
      // network's (the references), is the same.
      EXPECT_TRUE(torch::equal(torch::randn({3}, reference.generator()),
                               torch::randn({3}, fused.generator())))
          << what;
      EXPECT_TRUE(torch::equal(torch::rand({3}, net->generator()), net_next)) << what;
      compared += static_cast<int>(obs.size());
    }
  });
  EXPECT_GT(compared, 500);
}

TEST(FusedRdhNetTest, MaskedEntitiesAndTheNearestFrameMatchTheLibTorchPath) {
  const Variant v{"nearest3", ReferenceMode::kNearest, 3, false, StaticVelocity::kRelative};
  for (int w = 0; w < kWorldsPerCase; ++w) {
    const sim::Env env = RandomWorld("predator_prey", 6, 300 + w);
    ObsBatch obs = AllAgents(env);
    obs.entity_mask = torch::ones({obs.size(), obs.entity_pos.size(1)});
    obs.entity_mask.index_put_({torch::indexing::Slice(), w % obs.entity_pos.size(1)}, 0.0);
    RdhNet net = MakeNet(env, v, 300 + w);
    AgentPolicy fused(net.ptr(), /*nearest_frame=*/true);
    AgentPolicy reference(net.ptr(), /*nearest_frame=*/true);
    reference.set_fused(false);
    Cem a(CemConfig{}, 7), b(CemConfig{}, 7);
    ASSERT_TRUE(fused.fused(a));
    ASSERT_FALSE(reference.fused(b));
    ExpectClose(fused.Greedy(obs, a), reference.Greedy(obs, b), 1e-5, "world " + std::to_string(w));
  }
}

TEST(FusedRdhNetTest, RepacksWhenTheWeightsChange) {
  const sim::Env env = RandomWorld("navigation", 3, 5);
  const ObsBatch obs = AllAgents(env);
  const Variant v{"all", ReferenceMode::kAll, 1, false, StaticVelocity::kZero};
  RdhNet net = MakeNet(env, v, 1), other = MakeNet(env, v, 2);
  AgentPolicy policy(net.ptr());
  Cem cem(CemConfig{}, 3);
  ASSERT_TRUE(policy.fused(cem));
  const torch::Tensor before = policy.Greedy(obs, cem);
  {
    torch::NoGradGuard no_grad;  // as policy/weights.cc loads a blob: copies into the parameters
    auto src = other->named_parameters();
    for (auto& p : net->named_parameters()) p.value().copy_(src[p.key()]);
  }
  Cem x(CemConfig{}, 3), y(CemConfig{}, 3);
  const torch::Tensor got = policy.Greedy(obs, x);
  const torch::Tensor want = policy.GreedyLibTorch(obs, y);
  ExpectClose(got, want, 1e-5, "after the weights changed");
  EXPECT_FALSE(torch::allclose(got, before, 1e-3, 1e-3)) << "the new weights act differently";
}

TEST(FusedRdhNetTest, OtherNetworksAndDoublePrecisionTakeTheLibTorchPath) {
  const sim::Env env = RandomWorld("navigation", 3, 9);
  const nodes::PolicyLayout layout = nodes::MakePolicyLayout(env);
  HpnUtility hpn(
      HpnConfig{.entity_classes = layout.entity_classes, .class_dims = layout.class_dims});
  EXPECT_FALSE(FusedRdhNet::Supports(*hpn, CemConfig{}));
  AgentPolicy hpn_policy(hpn.ptr());
  EXPECT_FALSE(hpn_policy.fused(Cem(CemConfig{}, 1)));

  const Variant v{"all", ReferenceMode::kAll, 1, false, StaticVelocity::kZero};
  RdhNet net = MakeNet(env, v, 1);
  CemConfig three_d;
  three_d.action_dim = 3;
  EXPECT_FALSE(FusedRdhNet::Supports(*net, three_d));
  net->to(torch::kFloat64);
  EXPECT_FALSE(FusedRdhNet::Supports(*net, CemConfig{}));
  AgentPolicy policy(net.ptr());
  Cem a(CemConfig{}, 4), b(CemConfig{}, 4);
  const ObsBatch obs = AllAgents(env, torch::kFloat64);
  EXPECT_TRUE(torch::equal(policy.Greedy(obs, a), policy.GreedyLibTorch(obs, b)));
}

}  // namespace
}  // namespace rdh::policy
