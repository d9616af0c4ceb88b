#include "policy/fused_mlp.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <string>

#include "policy/agent_policy.h"
#include "tests/policy/worlds.h"

namespace rdh::policy {
namespace {

using rdh::testing::AllAgents;
using rdh::testing::RandomWorld;
using rdh::testing::Tasks;

// |a - b| <= tol * max(1, |b|) everywhere.
void ExpectClose(const torch::Tensor& a, const torch::Tensor& b, double tol,
                 const std::string& what) {
  ASSERT_EQ(a.sizes(), b.sizes()) << what;
  const torch::Tensor err = (a - b).abs();
  EXPECT_TRUE((err <= tol * b.abs().clamp_min(1.0)).all().item<bool>())
      << what << ": max error " << err.max().item<double>();
}

// The COMIX utility (agent ids) and the per-agent critic shape (none), with hidden widths that
// are and are not a multiple of the kernels' padding; Q spread like a trained network's.
struct Variant {
  std::string name;
  bool ids;
  std::vector<int64_t> hidden;
};

std::vector<Variant> Variants() {
  return {{"ids_64x64", true, {64, 64}}, {"no_ids_40x24x8", false, {40, 24, 8}}};
}

MlpUtility MakeNet(const sim::Env& env, const Variant& v, uint64_t seed) {
  MlpUtilityConfig c;
  c.obs_dim = env.flat_obs_dim();
  c.num_agents = v.ids ? env.num_agents() : 0;
  c.hidden = v.hidden;
  torch::manual_seed(seed);
  MlpUtility net(c);
  torch::NoGradGuard no_grad;
  for (auto& p : net->parameters()) p.mul_(3.0);
  return net;
}

template <typename F>
void ForEveryCase(uint64_t first_seed, F f) {
  for (const auto& task : Tasks()) {
    for (const Variant& v : Variants()) {
      for (int w = 0; w < 4; ++w) {
        const uint64_t seed = first_seed + w;
        const sim::Env env = RandomWorld(task.scenario, task.agents, seed);
        MlpUtility net = MakeNet(env, v, seed);
        f(task.name + " " + v.name + " world " + std::to_string(w), AllAgents(env), net, seed);
      }
    }
  }
}

TEST(FusedMlpTest, QEqualsTheLibTorchUtility) {
  ForEveryCase(10,
               [](const std::string& what, const ObsBatch& obs, MlpUtility& net, uint64_t seed) {
                 FusedMlp fast(*net);
                 torch::manual_seed(seed);
                 const torch::Tensor actions = torch::rand({obs.size(), 33, 2}) * 2 - 1;
                 torch::NoGradGuard no_grad;
                 const torch::Tensor want = net->Evaluate(net->Encode(obs), actions);
                 ExpectClose(fast.Q(obs, actions), want, 1e-5, what);
                 if (net->config().num_agents == 0) {  // no agent ids needed then
                   ObsBatch no_ids = obs;
                   no_ids.agent_id = torch::Tensor();
                   ExpectClose(fast.Q(no_ids, actions), want, 1e-5, what + " without ids");
                 }
               });
}

// Greedy on both paths for one squash and frame; counts the rows compared and the ties.
void CompareGreedy(const std::string& what, const ObsBatch& obs, MlpUtility& net, uint64_t seed,
                   CemSquash squash, bool framed, int64_t& compared, int64_t& ties) {
  CemConfig cc;
  cc.squash = squash;
  Cem reference(cc, seed), fused(cc, seed);
  FusedMlp fast(*net);
  torch::manual_seed(seed);
  const torch::Tensor angle = torch::rand({obs.size()}) * 6.2831853;
  const torch::Tensor frame =
      framed ? torch::stack({angle.cos(), angle.sin()}, 1) : torch::Tensor();
  const CemResult want = reference.Greedy(*net, obs, frame);
  const CemResult got = fast.Greedy(obs, fused, frame);
  const std::string where = what + (framed ? " framed" : "");
  ExpectClose(got.q, want.q, 1e-5, where + " q");
  // The same action, or (a ReLU network's flat regions give exact ties, broken by float
  // rounding) another with the same Q under the LibTorch utility.
  torch::NoGradGuard no_grad;
  const torch::Tensor q_of_got =
      net->Evaluate(net->Encode(obs), got.actions.unsqueeze(1)).squeeze(1);
  ExpectClose(q_of_got, want.q, 1e-5, where + " Q of the fused action");
  const torch::Tensor same = ((got.actions - want.actions).abs() <= 1e-5).all(1);
  ties += obs.size() - same.sum().item<int64_t>();
  compared += obs.size();
  // Both consumed the same draws: the next draw of either CEM generator is the same.
  EXPECT_TRUE(
      torch::equal(torch::randn({3}, reference.generator()), torch::randn({3}, fused.generator())))
      << where;
}

TEST(FusedMlpTest, GreedyActionEqualsTheLibTorchCem) {
  int64_t compared = 0, ties = 0;
  ForEveryCase(20,
               [&](const std::string& what, const ObsBatch& obs, MlpUtility& net, uint64_t seed) {
                 for (const CemSquash squash : {CemSquash::kBox, CemSquash::kDisk}) {
                   for (const bool framed : {false, true}) {
                     CompareGreedy(what, obs, net, seed, squash, framed, compared, ties);
                   }
                 }
               });
  EXPECT_GT(compared, 300);
  EXPECT_LT(ties, compared / 50) << ties << " of " << compared << " actions differ";
}

TEST(FusedMlpTest, RepacksWhenTheWeightsChangeAndAgentPolicyUsesIt) {
  const sim::Env env = RandomWorld("navigation", 3, 7);
  MlpUtility net = MakeNet(env, Variants()[0], 7);
  FusedMlp fast(*net);
  EXPECT_TRUE(fast.Current());
  {
    torch::NoGradGuard no_grad;
    for (auto& p : net->parameters()) p.mul_(0.5);
  }
  EXPECT_FALSE(fast.Current());
  fast.Pack();
  EXPECT_TRUE(fast.Current());
  const ObsBatch obs = AllAgents(env);
  const torch::Tensor actions = torch::rand({obs.size(), 9, 2});
  torch::NoGradGuard no_grad;
  ExpectClose(fast.Q(obs, actions), net->Evaluate(net->Encode(obs), actions), 1e-5, "repacked");

  // AgentPolicy takes the fused path for the MLP utility too, and it equals the LibTorch one.
  AgentPolicy policy(net.ptr());
  CemConfig cc;
  Cem a(cc, 3), b(cc, 3);
  EXPECT_TRUE(policy.fused(a));
  ExpectClose(policy.Greedy(obs, a), policy.GreedyLibTorch(obs, b), 1e-5, "AgentPolicy");
}

}  // namespace
}  // namespace rdh::policy
