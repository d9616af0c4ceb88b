#include "policy/rdhnet.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <numbers>

#include "learner/actor_critic.h"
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

// The classes of `layout` whose entities never move (landmarks, obstacles).
std::vector<int> StaticClasses(const nodes::PolicyLayout& layout) {
  std::vector<int> out;
  for (size_t c = 0; c < layout.class_kinds.size(); ++c) {
    const sim::EntityKind k = layout.class_kinds[c];
    if (k == sim::EntityKind::kLandmark || k == sim::EntityKind::kObstacle) {
      out.push_back(static_cast<int>(c));
    }
  }
  return out;
}

// RDHNet for `env`'s layout, with these references.
RdhNetConfig ConfigFor(const sim::Env& env, ReferenceMode refs, int k) {
  const nodes::PolicyLayout layout = nodes::MakePolicyLayout(env);
  RdhNetConfig c;
  c.entity_classes = layout.entity_classes;
  c.static_classes = StaticClasses(layout);
  c.references = refs;
  c.num_references = k;
  return c;
}

RdhNet MakeNet(const sim::Env& env, ReferenceMode refs, int k, bool compat = false,
               StaticVelocity static_velocity = StaticVelocity::kZero) {
  RdhNetConfig c = ConfigFor(env, refs, k);
  c.static_velocity = static_velocity;
  c.authors_compat = compat;
  return RdhNet(c);
}

constexpr StaticVelocity kStaticVelocities[] = {StaticVelocity::kZero, StaticVelocity::kRelative,
                                                StaticVelocity::kDirection};

torch::Tensor RandomActions(int64_t rows, uint64_t seed) {
  torch::manual_seed(seed);
  return torch::rand({rows, 2}) * 2 - 1;
}

torch::Tensor RotateActions(const torch::Tensor& a, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return torch::stack(
      {c * a.select(1, 0) - s * a.select(1, 1), s * a.select(1, 0) + c * a.select(1, 1)}, 1);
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
double WorstRotationChange(const RefCase& r, bool compat,
                           StaticVelocity static_velocity = StaticVelocity::kZero) {
  double worst = 0;
  sim::Rng angles(123);
  for (const auto& task : Tasks()) {
    for (int w = 0; w < kWorldsPerTask; ++w) {
      const sim::Env env = RandomWorld(task.scenario, task.agents, 1000 + w);
      RdhNet net = MakeNet(env, r.mode, std::max(r.k, 1), compat, static_velocity);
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
  for (const StaticVelocity v : kStaticVelocities) {
    for (const RefCase& r : kRefCases) {
      EXPECT_LT(WorstRotationChange(r, /*compat=*/false, v), 1e-5)
          << r.name << " static_velocity " << StaticVelocityName(v);
    }
  }
}

// RDHNet's actor (ActorImpl with an RdhNetConfig) for `env`'s layout.
Actor MakeRdhActor(const sim::Env& env, ReferenceMode refs, int k) {
  const nodes::PolicyLayout layout = nodes::MakePolicyLayout(env);
  ActorConfig a;
  a.obs_dim = layout.flat_dim;
  a.num_agents = layout.num_agents;
  a.rdhnet = ConfigFor(env, refs, k);
  return Actor(a);
}

TEST(RdhActorTest, RotatingTheWorldRotatesTheForce) {
  // Every reference choice, every task: the force of the turned and shifted world is the force
  // turned by the same angle, to float precision; and the force lies in the unit disk.
  sim::Rng angles(321);
  for (const RefCase& r : {kRefCases[0], kRefCases[1]}) {
    for (const auto& task : Tasks()) {
      for (int w = 0; w < 10; ++w) {
        const sim::Env env = RandomWorld(task.scenario, task.agents, 2000 + w);
        Actor actor = MakeRdhActor(env, r.mode, std::max(r.k, 1));
        torch::NoGradGuard no_grad;
        const double angle = angles.Uniform(0, 2 * std::numbers::pi);
        const sim::Env turned = Transformed(env, angle, sim::Vec2(angles.Uniform(-3, 3), 1.5));
        const torch::Tensor a = actor->forward(AllAgents(env));
        const torch::Tensor ar = actor->forward(AllAgents(turned));
        EXPECT_LT(MaxRelativeDiff(RotateActions(a, angle), ar), 1e-5)
            << r.name << " " << task.scenario << " world " << w;
        EXPECT_LE(a.norm(2, 1).max().item<double>(), 1.0);
        EXPECT_GT(a.abs().max().item<double>(), 1e-4) << "the force is not trivially zero";
      }
    }
  }
}

TEST(RdhActorTest, EquivarianceIsExactInDoublePrecisionAndTheMlpActorHasNone) {
  const sim::Env env = RandomWorld("predator_prey", 3, 78);
  const double angle = 2.2;
  const sim::Env turned = Transformed(env, angle, sim::Vec2(1, 2));
  Actor actor = MakeRdhActor(env, ReferenceMode::kAll, 1);
  actor->to(torch::kFloat64);
  torch::NoGradGuard no_grad;
  const torch::Tensor a = actor->forward(AllAgents(env, torch::kFloat64));
  EXPECT_LT(
      MaxRelativeDiff(RotateActions(a, angle), actor->forward(AllAgents(turned, torch::kFloat64))),
      1e-12);
  // The negative control: the MLP actor of the paper's baselines turns with nothing.
  ActorConfig m;
  m.obs_dim = nodes::MakePolicyLayout(env).flat_dim;
  m.num_agents = 3;
  Actor mlp(m);
  mlp->to(torch::kFloat64);
  const torch::Tensor b = mlp->forward(AllAgents(env, torch::kFloat64));
  EXPECT_GT(
      MaxRelativeDiff(RotateActions(b, angle), mlp->forward(AllAgents(turned, torch::kFloat64))),
      1e-3);
}

TEST(RdhActorTest, PermutingEntitiesOfAClassLeavesTheForceAndGradientsFlow) {
  const sim::Env env = RandomWorld("navigation", 3, 79);
  Actor actor = MakeRdhActor(env, ReferenceMode::kAll, 1);
  ObsBatch obs = AllAgents(env);
  const torch::Tensor a = actor->forward(obs);
  // The landmarks (the last 3 entities of cn3's layout) in another order.
  ObsBatch swapped = obs;
  const torch::Tensor order = torch::tensor({0, 1, 4, 2, 3}, torch::kInt64);
  swapped.entity_pos = obs.entity_pos.index_select(1, order);
  swapped.entity_vel = obs.entity_vel.index_select(1, order);
  EXPECT_LT(MaxRelativeDiff(a.detach(), actor->forward(swapped).detach()), 1e-5);
  // The actor loss reaches the encoder and the force head; Architecture names both.
  a.pow(2).sum().backward();
  int with_grad = 0;
  for (const auto& p : actor->named_parameters()) {
    if (p.value().grad().defined() && p.value().grad().abs().sum().item<double>() > 0) ++with_grad;
  }
  EXPECT_GT(with_grad, 4);
  EXPECT_EQ(actor->Architecture().rfind("actor/rdhnet rdhnet/1 classes=[0,0,1,1,1]", 0), 0u)
      << actor->Architecture();
}

// RDHNet as FACMAC's and IDDPG's critic (learner.critic: rdhnet): the learner's per-agent critic
// is RDHNet's utility, so Q_i is unchanged when the world and the action turn together, and the
// actor's loss reaches RDHNet's actor through it.
TEST(RdhCriticTest, TheCriticIsRdhNetInvariantAndTheActorLearnsThroughIt) {
  const sim::Env env = RandomWorld("predator_prey", 3, 81);
  const nodes::PolicyLayout layout = nodes::MakePolicyLayout(env);
  for (const auto kind : {learner::ActorCriticKind::kFacmac, learner::ActorCriticKind::kIddpg}) {
    learner::ActorCriticConfig c;
    c.kind = kind;
    c.rdhnet_actor = c.rdhnet_critic = ConfigFor(env, ReferenceMode::kAll, 1);
    learner::ActorCritic ac(c, env.num_agents(), layout.flat_dim, env.state_dim());
    UtilityNet& critic = *ac.agent_critic();
    EXPECT_EQ(critic.Architecture(), RdhNet(*c.rdhnet_critic)->Architecture());
    const double angle = 0.9;
    const sim::Env turned = Transformed(env, angle, sim::Vec2(-1, 2));
    const torch::Tensor a = RandomActions(env.num_agents(), 5);
    {
      torch::NoGradGuard no_grad;
      EXPECT_LT(MaxRelativeDiff(critic.Forward(AllAgents(env), a),
                                critic.Forward(AllAgents(turned), RotateActions(a, angle))),
                1e-5);
    }
    const ObsBatch obs = AllAgents(env);
    (-critic.Forward(obs, ac.actor().forward(obs)).sum()).backward();
    int with_grad = 0;
    for (const auto& p : ac.actor().named_parameters()) {
      if (p.value().grad().defined() && p.value().grad().abs().sum().item<double>() > 0)
        ++with_grad;
    }
    EXPECT_GT(with_grad, 4) << learner::ActorCriticKindName(kind);
  }
}

TEST(RdhNetTest, AuthorsCompatModeIsNotExactlyRotationInvariant) {
  // Their raw relative velocity is expressed in world axes.
  EXPECT_GT(WorstRotationChange(kRefCases[0], /*compat=*/true), 1e-3);
}

TEST(RdhNetTest, InvarianceIsExactInDoublePrecision) {
  const sim::Env env = RandomWorld("predator_prey", 3, 77);
  for (const StaticVelocity v : kStaticVelocities) {
    RdhNet net = MakeNet(env, ReferenceMode::kAll, 1, /*compat=*/false, v);
    net->to(torch::kFloat64);
    torch::NoGradGuard no_grad;
    const double angle = 2.2;
    const torch::Tensor a = RandomActions(3, 1).to(torch::kFloat64);
    const torch::Tensor q = net->Forward(AllAgents(env, torch::kFloat64), a);
    const torch::Tensor qr =
        net->Forward(AllAgents(Transformed(env, angle, sim::Vec2(1, 2)), torch::kFloat64),
                     RotateActions(a, angle));
    EXPECT_LT(MaxRelativeDiff(q, qr), 1e-12) << StaticVelocityName(v);
  }
}

// One agent observing an ally at (1, 0) moving with (0, 0.5) and a landmark at (0, 2); the agent
// itself moves with (0.3, -0.4). Classes: 0 = ally, 1 = landmark (static).
ObsBatch HandBuiltObservation() {
  const auto f64 = torch::TensorOptions().dtype(torch::kFloat64);
  ObsBatch b;
  b.entity_pos = torch::tensor({1.0, 0.0, 0.0, 2.0}, f64).view({1, 2, 2});
  b.entity_vel = torch::tensor({0.0, 0.5, 0.0, 0.0}, f64).view({1, 2, 2});
  b.own_vel = torch::tensor({0.3, -0.4}, f64).view({1, 2});
  b.own_pos = torch::zeros({1, 2}, f64);
  return b;
}

RdhNet HandBuiltNet(StaticVelocity v, ReferenceMode refs = ReferenceMode::kAll, bool compat = false,
                    double scale = 1.0) {
  RdhNetConfig c;
  c.entity_classes = {0, 1};
  c.static_classes = {1};
  c.static_velocity = v;
  c.static_velocity_scale = scale;
  c.references = refs;
  c.num_references = 1;
  c.authors_compat = compat;
  c.eps = 1e-12;
  RdhNet net(c);
  net->to(torch::kFloat64);
  return net;
}

TEST(RdhNetTest, PairFeaturesOfAHandBuiltWorldEqualHandComputedValues) {
  // f(k, j) = [RBF_0, RBF_5, RBF_10 of d_j, sin, cos(theta_j - theta_k), sin, cos(alpha_j -
  // theta_k), (v_j - v_k) turned by -theta_k]; the landmark's velocity is -own_vel = (-0.3, 0.4)
  // in the authors' input (direction (-0.6, 0.8)) and 0 in the zero input.
  auto rbf = [](double d) {
    return std::vector<double>{std::exp(-0.02 * d * d), std::exp(-0.02 * (d - 5) * (d - 5)),
                               std::exp(-0.02 * (d - 10) * (d - 10))};
  };
  auto row = [&](double d, std::vector<double> rest) {
    std::vector<double> r = rbf(d);
    r.insert(r.end(), rest.begin(), rest.end());
    return r;
  };
  // Reference k = 0 (the ally, theta_k = 0) and k = 1 (the landmark, theta_k = pi/2: a vector
  // (x, y) in its frame is (y, -x)).
  const std::vector<std::vector<double>> relative = {
      row(1, {0, 1, 1, 0, 0, 0}),             // k=0, j=0: the pair j = k; alpha_0 = pi/2
      row(2, {1, 0, 0.8, -0.6, -0.3, -0.1}),  // k=0, j=1: v_1 - v_0 = (-0.3, -0.1)
      row(1, {-1, 0, 0, 1, 0.1, -0.3}),       // k=1, j=0: v_0 - v_1 = (0.3, 0.1) -> (0.1, -0.3)
      row(2, {0, 1, 0.6, 0.8, 0, 0}),         // k=1, j=1: alpha_1 - pi/2 has sin 0.6, cos 0.8
  };
  const std::vector<std::vector<double>> zero = {
      row(1, {0, 1, 1, 0, 0, 0}),
      row(2, {1, 0, 0, 0, 0, -0.5}),  // a zero velocity has no direction: sin = cos = 0
      row(1, {-1, 0, 0, 1, 0.5, 0}),  // v_0 - 0 = (0, 0.5) -> (0.5, 0)
      row(2, {0, 1, 0, 0, 0, 0}),
  };
  // Only the direction: the landmark's velocity is the unit vector (-0.6, 0.8); the relative input
  // scaled by 0.5: (-0.15, 0.2). The bearing of the landmark's velocity is the same in all three.
  const std::vector<std::vector<double>> direction = {
      row(1, {0, 1, 1, 0, 0, 0}),
      row(2, {1, 0, 0.8, -0.6, -0.6, 0.3}),  // v_1 - v_0 = (-0.6, 0.3)
      row(1, {-1, 0, 0, 1, -0.3, -0.6}),     // v_0 - v_1 = (0.6, -0.3) -> (-0.3, -0.6)
      row(2, {0, 1, 0.6, 0.8, 0, 0}),
  };
  const std::vector<std::vector<double>> half = {
      row(1, {0, 1, 1, 0, 0, 0}),
      row(2, {1, 0, 0.8, -0.6, -0.15, -0.3}),  // v_1 - v_0 = (-0.15, -0.3)
      row(1, {-1, 0, 0, 1, 0.3, -0.15}),       // v_0 - v_1 = (0.15, 0.3) -> (0.3, -0.15)
      row(2, {0, 1, 0.6, 0.8, 0, 0}),
  };
  struct Case {
    StaticVelocity mode;
    double scale;
    const std::vector<std::vector<double>>& expected;
  };
  const ObsBatch obs = HandBuiltObservation();
  const torch::Tensor refs = torch::tensor({int64_t{0}, int64_t{1}}).view({1, 2});
  for (const auto& [mode, scale, expected] :
       {Case{StaticVelocity::kRelative, 1.0, relative}, Case{StaticVelocity::kZero, 1.0, zero},
        Case{StaticVelocity::kDirection, 1.0, direction},
        Case{StaticVelocity::kRelative, 0.5, half}}) {
    RdhNet net = HandBuiltNet(mode, ReferenceMode::kAll, /*compat=*/false, scale);
    const torch::Tensor f = net->PairFeatures(obs, refs);  // [1, K=2, E=2, 9]
    ASSERT_EQ(f.sizes(), (torch::IntArrayRef{1, 2, 2, 9}));
    for (int k = 0; k < 2; ++k) {
      for (int j = 0; j < 2; ++j) {
        for (int x = 0; x < 9; ++x) {
          EXPECT_NEAR(f[0][k][j][x].item<double>(), expected[2 * k + j][x], 1e-9)
              << StaticVelocityName(mode) << " x" << scale << " k=" << k << " j=" << j
              << " feature " << x;
        }
      }
    }
  }
}

TEST(RdhNetTest, QDependsOnTheAgentsOwnVelocityExceptWithTheZeroInput) {
  // The same relative world seen by an agent at rest and by one moving: with the authors' input
  // (and its direction-only variant) the landmarks move relative to the agent and Q changes; with
  // the zero input nothing that Q reads depends on the agent's own velocity.
  const sim::Env env = RandomWorld("navigation", 3, 31);
  const torch::Tensor a = RandomActions(3, 4);
  ObsBatch resting = AllAgents(env);
  resting.own_vel = torch::zeros_like(resting.own_vel);
  ObsBatch moving = resting;
  moving.own_vel = torch::tensor({0.8f, -0.2f, -0.5f, 0.4f, 0.1f, 0.9f}).view({3, 2});
  torch::NoGradGuard no_grad;
  for (const StaticVelocity v : kStaticVelocities) {
    torch::manual_seed(3);
    RdhNet net = MakeNet(env, ReferenceMode::kAll, 1, /*compat=*/false, v);
    const torch::Tensor q_moving = net->Forward(moving, a);
    const double change = MaxRelativeDiff(net->Forward(resting, a), q_moving);
    if (v == StaticVelocity::kZero) {
      EXPECT_EQ(change, 0.0) << "the zero input reads the agent's own velocity";
    } else {
      EXPECT_GT(change, 1e-3) << "Q ignores the agent's own velocity " << StaticVelocityName(v);
    }
    // Three times as fast in the same direction: only the relative input sees the speed.
    ObsBatch faster = moving;
    faster.own_vel = moving.own_vel * 3.0f;
    const double speed_change = MaxRelativeDiff(q_moving, net->Forward(faster, a));
    if (v == StaticVelocity::kRelative) {
      EXPECT_GT(speed_change, 1e-3) << "the relative input ignores the agent's speed";
    } else {
      EXPECT_LT(speed_change, 1e-5) << StaticVelocityName(v) << " reads the agent's speed";
    }
  }
}

TEST(RdhNetTest, QDependsOnTheDirectionOfTheCandidateAction) {
  // Eight actions of the same length in eight directions get eight different utilities. The
  // authors' ReLU over the head's input clips sin and cos of the action's angle at 0, so every
  // direction in the quadrant where both are negative (angles in (pi, 3 pi / 2) from the
  // reference, here the ally on the x axis) gets the same utility.
  const ObsBatch obs = HandBuiltObservation();
  torch::NoGradGuard no_grad;
  auto utilities = [&](bool compat, const std::vector<double>& angles) {
    torch::manual_seed(11);
    RdhNet net = HandBuiltNet(StaticVelocity::kRelative, ReferenceMode::kNearest, compat);
    std::vector<double> a;
    for (double t : angles) a.insert(a.end(), {0.7 * std::cos(t), 0.7 * std::sin(t)});
    const torch::Tensor q = net->Evaluate(
        net->Encode(obs),
        torch::tensor(a, torch::TensorOptions().dtype(torch::kFloat64)).view({1, -1, 2}));
    return std::vector<double>(q.data_ptr<double>(), q.data_ptr<double>() + q.numel());
  };
  std::vector<double> compass;
  for (int d = 0; d < 8; ++d) compass.push_back(d * std::numbers::pi / 4 + 0.1);
  const std::vector<double> q = utilities(false, compass);
  for (size_t i = 0; i < q.size(); ++i) {
    for (size_t j = i + 1; j < q.size(); ++j) {
      EXPECT_GT(std::abs(q[i] - q[j]), 1e-9) << "directions " << i << " and " << j;
    }
  }
  const std::vector<double> clipped = {3.4, 3.9, 4.5};  // all in (pi, 3 pi / 2)
  const std::vector<double> qc = utilities(true, clipped);
  EXPECT_DOUBLE_EQ(qc[0], qc[1]);
  EXPECT_DOUBLE_EQ(qc[0], qc[2]);
  const std::vector<double> qn = utilities(false, clipped);
  EXPECT_GT(std::abs(qn[0] - qn[1]), 1e-9);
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
          Q(*mlp, nullptr, env, a),
          Q(*mlp, nullptr, Transformed(env, 1.0, sim::Vec2(0.5, 0)), RotateActions(a, 1.0)));
      changed += diff > 1e-3;
    }
  }
  EXPECT_GT(changed, worlds * 9 / 10);
}

TEST(BaselineTest, HpnIsPermutationInvariantButNotRotationInvariant) {
  const sim::Env env = RandomWorld("predator_prey", 6, 4);
  const auto layout = nodes::MakePolicyLayout(env);
  HpnUtility hpn(
      HpnConfig{.entity_classes = layout.entity_classes, .class_dims = layout.class_dims});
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

TEST(RdhNetTest, TheFoldedHeadGivesTheSameQAndGradients) {
  // 120 rows x 3 references = 360 >= the folding threshold; double precision, so the two
  // arithmetics must agree to ~1e-12, and the fold must actually change the arithmetic.
  std::vector<ObsBatch> worlds;
  for (int w = 0; w < 40; ++w) worlds.push_back(AllAgents(RandomWorld("navigation", 3, 50 + w)));
  auto cat = [&](torch::Tensor ObsBatch::*field) {
    std::vector<torch::Tensor> parts;
    for (const ObsBatch& o : worlds) parts.push_back(o.*field);
    return torch::cat(parts).to(torch::kFloat64);
  };
  ObsBatch obs;
  obs.entity_pos = cat(&ObsBatch::entity_pos);
  obs.entity_vel = cat(&ObsBatch::entity_vel);
  obs.own_vel = cat(&ObsBatch::own_vel);
  const sim::Env env = RandomWorld("navigation", 3, 50);
  const torch::Tensor actions = (torch::rand({obs.size(), 2}) * 2 - 1).to(torch::kFloat64);
  std::vector<torch::Tensor> q, grads;
  for (bool fold : {false, true}) {
    RdhNetConfig c = MakeNet(env, ReferenceMode::kRandom, 3)->config();
    c.fold_head = fold;
    torch::manual_seed(8);
    RdhNet net(c);
    net->to(torch::kFloat64);
    net->generator().set_current_seed(2);
    const torch::Tensor out = net->Forward(obs, actions);
    out.sum().backward();
    q.push_back(out.detach());
    std::vector<torch::Tensor> g;
    for (const auto& p : net->parameters()) g.push_back(p.grad().reshape({-1}));
    grads.push_back(torch::cat(g));
  }
  EXPECT_LT(MaxRelativeDiff(q[1], q[0]), 1e-10);
  EXPECT_LT(MaxRelativeDiff(grads[1], grads[0]), 1e-9);
  EXPECT_FALSE(torch::equal(q[1], q[0])) << "the folded arithmetic was not used";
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
  // The disk actor (the same MLP, its output's length squashed) keeps every force in the unit
  // disk and off the box's corners, at the heading of the MLP's raw output, and names its
  // squash in the architecture.
  torch::manual_seed(4);
  Actor disk(ActorConfig{.obs_dim = 18, .num_agents = 3, .disk = true});
  const torch::Tensor d = disk->forward(obs);
  EXPECT_LT(d.norm(2, 1).max().item<float>(), 1.0f + 1e-6f);
  EXPECT_EQ((d.abs() > 0.95).all(1).sum().item<int64_t>(), 0);
  ObsBatch calm = obs;  // inputs where tanh is far from saturating: atanh recovers the MLP's output
  calm.flat = obs.flat * 0.01;
  const torch::Tensor raw = torch::atanh(actor->forward(calm)).to(torch::kFloat64);
  const torch::Tensor dc = disk->forward(calm).to(torch::kFloat64);
  EXPECT_LT(actor->forward(calm).abs().max().item<float>(), 0.9f);
  const torch::Tensor cos = (raw * dc).sum(1) / (raw.norm(2, 1) * dc.norm(2, 1));
  EXPECT_GT(cos.min().item<double>(), 0.9999);
  EXPECT_EQ(disk->Architecture(), actor->Architecture() + " squash=disk");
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
