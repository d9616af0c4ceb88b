#include "learner/actor_critic.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <map>

namespace rdh::learner {
namespace {

constexpr int kAgents = 3, kSteps = 5, kFlat = 6, kEntities = 2;
const EpisodeSpec kSpec{kAgents, kSteps, kAgents* kFlat, kEntities, kFlat, 2};

// A fixed random batch of 4 episodes (the last step of episode 3 is padding).
EpisodeBatch RandomBatch(uint64_t seed) {
  torch::manual_seed(seed);
  EpisodeBatch b = EpisodeBatch::Zeros(kSpec, 4);
  b.flat.copy_(torch::randn_like(b.flat));
  b.state.copy_(torch::randn_like(b.state));
  b.actions.copy_(torch::rand_like(b.actions) * 2 - 1);
  b.reward.copy_(torch::randn_like(b.reward));
  b.filled.fill_(1.0);
  b.filled[3][kSteps - 1] = 0.0;
  return b;
}

ActorCriticConfig Config(ActorCriticKind kind) {
  ActorCriticConfig c;
  c.kind = kind;
  c.actor_lr = c.critic_lr = 1e-3;
  c.hidden = {32, 32};
  c.mixer_embed = 16;
  return c;
}

std::unique_ptr<ActorCritic> Make(ActorCriticKind kind, ActorCriticConfig c) {
  torch::manual_seed(7);
  c.kind = kind;
  return std::make_unique<ActorCritic>(c, kAgents, kFlat, kAgents * kFlat);
}

using Snapshot = std::map<std::string, torch::Tensor>;
Snapshot Take(torch::nn::Module& m) {
  Snapshot s;
  for (const auto& p : m.named_parameters(true)) s[p.key()] = p.value().detach().clone();
  return s;
}
bool Same(const Snapshot& a, torch::nn::Module& m) {
  for (const auto& p : m.named_parameters(true)) {
    if (!torch::equal(a.at(p.key()), p.value())) return false;
  }
  return true;
}

struct AllSnapshots {
  Snapshot actor;
  std::vector<Snapshot> critic;
};
AllSnapshots TakeAll(ActorCritic& ac) {
  AllSnapshots s{Take(ac.actor()), {}};
  for (auto* m : ac.critic_modules()) s.critic.push_back(Take(*m));
  return s;
}
bool CriticSame(const AllSnapshots& s, ActorCritic& ac) {
  const auto modules = ac.critic_modules();
  for (size_t i = 0; i < modules.size(); ++i) {
    if (!Same(s.critic[i], *modules[i])) return false;
  }
  return true;
}

class ActorCriticKinds : public ::testing::TestWithParam<ActorCriticKind> {};

TEST_P(ActorCriticKinds, CriticStepLeavesTheActorAndActorStepLeavesTheCritic) {
  auto ac = Make(GetParam(), Config(GetParam()));
  const EpisodeBatch b = RandomBatch(1);
  AllSnapshots before = TakeAll(*ac);
  ac->TrainCritic(b);
  EXPECT_TRUE(Same(before.actor, ac->actor())) << "the critic step moved the actor";
  EXPECT_FALSE(CriticSame(before, *ac)) << "the critic step did not move the critic";
  before = TakeAll(*ac);
  ac->TrainActor(b);
  EXPECT_FALSE(Same(before.actor, ac->actor())) << "the actor step did not move the actor";
  EXPECT_TRUE(CriticSame(before, *ac)) << "the actor step moved the critic or the mixer";
  for (auto* m : ac->critic_modules()) {
    for (const auto& p : m->parameters()) {
      EXPECT_TRUE(!p.grad().defined() || p.grad().abs().sum().item<double>() == 0.0)
          << "the actor step left gradients on the critic";
    }
  }
}

TEST_P(ActorCriticKinds, RepeatedStepsOnAFixedBatchReduceBothLosses) {
  ActorCriticConfig c = Config(GetParam());
  c.gamma = 0.0;  // fixed regression targets: y = r
  auto ac = Make(GetParam(), c);
  const EpisodeBatch b = RandomBatch(2);
  const double critic0 = ac->CriticLoss(b).item<double>();
  for (int k = 0; k < 200; ++k) ac->TrainCritic(b);
  const double critic1 = ac->CriticLoss(b).item<double>();
  EXPECT_LT(critic1, 0.5 * critic0) << critic0 << " -> " << critic1;
  // The actor ascends the (now fixed) critic.
  const double actor0 = ac->ActorLoss(b).item<double>();
  for (int k = 0; k < 100; ++k) ac->TrainActor(b);
  const double actor1 = ac->ActorLoss(b).item<double>();
  EXPECT_LT(actor1, actor0 - 1e-3) << actor0 << " -> " << actor1;
}

TEST_P(ActorCriticKinds, CheckpointsRoundTripExactly) {
  ActorCriticConfig c = Config(GetParam());
  c.tau = 0.25;
  auto ac = Make(GetParam(), c);
  const EpisodeBatch b = RandomBatch(3);
  for (int k = 0; k < 3; ++k) ac->Train(b);
  EXPECT_EQ(ac->gradient_steps(), 3);
  torch::serialize::OutputArchive out;
  ac->Save(out);
  std::ostringstream bytes;
  out.save_to(bytes);
  auto other = Make(GetParam(), c);
  torch::serialize::InputArchive in;
  std::istringstream read(bytes.str());
  in.load_from(read);
  other->Load(in);
  EXPECT_EQ(other->gradient_steps(), 3);
  const TrainStats a = ac->Train(b), o = other->Train(b);
  EXPECT_DOUBLE_EQ(a.loss, o.loss);
  EXPECT_DOUBLE_EQ(a.actor_loss, o.actor_loss);
  EXPECT_TRUE(torch::equal(ac->Targets(b), other->Targets(b)));
}

INSTANTIATE_TEST_SUITE_P(All, ActorCriticKinds,
                         ::testing::Values(ActorCriticKind::kFacmac, ActorCriticKind::kMaddpg,
                                           ActorCriticKind::kIddpg),
                         [](const auto& info) {
                           return std::string(ActorCriticKindName(info.param));
                         });

// The actor's gradient for a given batch, flattened.
torch::Tensor ActorGradient(ActorCritic& ac, const EpisodeBatch& b) {
  ac.actor().zero_grad();
  ac.ActorLoss(b).backward();
  std::vector<torch::Tensor> g;
  for (const auto& p : ac.actor().parameters()) g.push_back(p.grad().flatten().clone());
  return torch::cat(g);
}

TEST(ActorCriticTest, FacmacActorGradientFlowsThroughTheMixer) {
  auto ac = Make(ActorCriticKind::kFacmac, Config(ActorCriticKind::kFacmac));
  ASSERT_NE(ac->mixer(), nullptr);
  const EpisodeBatch b = RandomBatch(4);
  const torch::Tensor g0 = ActorGradient(*ac, b);
  double mixer_grad = 0;
  for (const auto& p : ac->mixer()->parameters()) mixer_grad += p.grad().abs().sum().item<double>();
  EXPECT_GT(mixer_grad, 0.0) << "the actor loss does not reach the mixer";
  {  // another mixer, the same critics: another actor gradient
    torch::NoGradGuard no_grad;
    for (auto& p : ac->mixer()->parameters()) p.mul_(1.5).add_(0.1);
  }
  const torch::Tensor g1 = ActorGradient(*ac, b);
  EXPECT_GT((g1 - g0).abs().max().item<double>(), 1e-6);
}

TEST(ActorCriticTest, IddpgActorGradientIsThatOfEachAgentsOwnCritic) {
  auto ac = Make(ActorCriticKind::kIddpg, Config(ActorCriticKind::kIddpg));
  EXPECT_EQ(ac->mixer(), nullptr);
  EXPECT_EQ(ac->central_critic(), nullptr);
  const EpisodeBatch b = RandomBatch(5);
  const torch::Tensor g = ActorGradient(*ac, b);
  // By hand: -masked mean over (b, t, agent) of Q_i(o_i, mu(o_i)) + reg * mean of mu^2.
  ac->actor().zero_grad();
  const policy::ObsBatch obs = b.Observations(0, kSteps);
  const torch::Tensor mu = ac->actor().forward(obs);
  const torch::Tensor q = ac->agent_critic()->Forward(obs, mu).view({4, kSteps, kAgents});
  const torch::Tensor mask = b.filled.unsqueeze(2).expand_as(q);
  const torch::Tensor reg =
      (mu.pow(2).mean(-1).view({4, kSteps, kAgents}) * mask).sum() / mask.sum();
  (-(q * mask).sum() / mask.sum() + ac->config().action_reg * reg).backward();
  std::vector<torch::Tensor> h;
  for (const auto& p : ac->actor().parameters()) h.push_back(p.grad().flatten());
  EXPECT_TRUE(torch::allclose(g, torch::cat(h), 1e-5, 1e-7));
}

TEST(ActorCriticTest, MaddpgCriticSeesEveryAgentsActionAndTheActorLossTheOthersBufferActions) {
  auto ac = Make(ActorCriticKind::kMaddpg, Config(ActorCriticKind::kMaddpg));
  ASSERT_NE(ac->central_critic(), nullptr);
  torch::NoGradGuard no_grad;
  const torch::Tensor state = torch::randn({8, kAgents * kFlat});
  const torch::Tensor actions = torch::rand({8, kAgents, 2}) * 2 - 1;
  const torch::Tensor q = ac->central_critic()->forward(state, actions);
  for (int j = 0; j < kAgents; ++j) {
    torch::Tensor other = actions.clone();
    other.select(1, j).mul_(-1.0);
    EXPECT_GT((ac->central_critic()->forward(state, other) - q).abs().max().item<double>(), 1e-6)
        << "the critic ignores agent " << j << "'s action";
  }
  // Agent i's actor loss keeps the others' buffer actions: changing them changes the loss; the
  // per-agent methods ignore the buffer's actions in their actor loss.
  EpisodeBatch b = RandomBatch(6);
  const double before = ac->ActorLoss(b).item<double>();
  EpisodeBatch changed = RandomBatch(6);
  changed.actions.mul_(-1.0);
  EXPECT_GT(std::abs(ac->ActorLoss(changed).item<double>() - before), 1e-6);
  for (ActorCriticKind k : {ActorCriticKind::kFacmac, ActorCriticKind::kIddpg}) {
    auto per_agent = Make(k, Config(k));
    EXPECT_DOUBLE_EQ(per_agent->ActorLoss(b).item<double>(),
                     per_agent->ActorLoss(changed).item<double>());
  }
}

TEST(ActorCriticTest, TdTargetsBootstrapOnTheTargetNetworksAndStopAtTerminals) {
  ActorCriticConfig c = Config(ActorCriticKind::kIddpg);
  c.gamma = 0.5;
  auto ac = Make(ActorCriticKind::kIddpg, c);
  EpisodeBatch b = RandomBatch(7);
  b.terminal[0][1] = 1.0;
  const torch::Tensor y = ac->Targets(b);  // [B, T, n]
  ASSERT_EQ(y.sizes(), (std::vector<int64_t>{4, kSteps, kAgents}));
  // Terminal step: y = r for every agent.
  for (int i = 0; i < kAgents; ++i)
    EXPECT_NEAR(y[0][1][i].item<double>(), b.reward[0][1].item<double>(), 1e-6);
  // Otherwise r + gamma * Q'(o', mu'(o')) with the (initially identical) target networks.
  torch::NoGradGuard no_grad;
  const policy::ObsBatch next = b.Observations(1, kSteps);
  const torch::Tensor q =
      ac->agent_critic()->Forward(next, ac->actor().forward(next)).view({4, kSteps, kAgents});
  EXPECT_NEAR(y[2][3][1].item<double>(),
              b.reward[2][3].item<double>() + 0.5 * q[2][3][1].item<double>(), 1e-5);
}

TEST(ActorCriticTest, RejectsBadConfigs) {
  ActorCriticConfig c;
  c.critic_lr = 0;
  EXPECT_THROW(ActorCritic(c, 2, 4, 8), std::invalid_argument);
  c = ActorCriticConfig();
  c.action_reg = -1;
  EXPECT_THROW(ActorCritic(c, 2, 4, 8), std::invalid_argument);
}

}  // namespace
}  // namespace rdh::learner
