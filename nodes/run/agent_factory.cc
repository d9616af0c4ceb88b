#include "nodes/run/agent_factory.h"

#include <torch/torch.h>

#include "nodes/run/checkpoint.h"
#include "nodes/run/policy_input.h"
#include "nodes/run/seeds.h"
#include "policy/hpn.h"
#include "policy/mlp.h"
#include "policy/rdhnet.h"

namespace rdh::nodes {

namespace {

// RDHNet as the policy section configures it, for the utility and for the actor alike.
policy::RdhNetConfig RdhNetConfigOf(const PolicySection& p, const PolicyLayout& layout,
                                    uint64_t seed) {
  policy::RdhNetConfig c;
  c.entity_classes = layout.entity_classes;
  c.references = p.references;
  c.num_references = p.num_references;
  c.static_velocity = p.static_velocity;
  c.static_velocity_scale = p.static_velocity_scale;
  for (size_t k = 0; k < layout.class_kinds.size(); ++k) {
    const sim::EntityKind kind = layout.class_kinds[k];
    if (kind == sim::EntityKind::kLandmark || kind == sim::EntityKind::kObstacle) {
      c.static_classes.push_back(static_cast<int>(k));
    }
  }
  c.authors_compat = p.authors_compat;
  c.fold_head = p.fold_head;
  c.seed = seed;
  return c;
}

// The actor-critic settings of a run: its actor RDHNet's when policy.network is rdhnet, its
// per-agent critic RDHNet's when learner.critic is (drawing its own random references).
learner::ActorCriticConfig ActorCriticOf(const RunConfig& c, const PolicyLayout& layout) {
  learner::ActorCriticConfig a = c.learner.actor_critic;
  a.actor_disk = c.policy.actor_squash == policy::CemSquash::kDisk;
  if (c.policy.network == NetworkKind::kRdhNet)
    a.rdhnet_actor = RdhNetConfigOf(c.policy, layout, c.seed);
  if (c.learner.critic == NetworkKind::kRdhNet)
    a.rdhnet_critic = RdhNetConfigOf(c.policy, layout, seeds::CriticReferences(c.seed));
  return a;
}

}  // namespace

learner::UtilityFactory MakeUtilityFactory(const PolicySection& p, const PolicyLayout& layout,
                                           uint64_t seed) {
  switch (p.network) {
    case NetworkKind::kRdhNet: {
      const policy::RdhNetConfig c = RdhNetConfigOf(p, layout, seed);
      return [c] { return std::make_shared<policy::RdhNetImpl>(c); };
    }
    case NetworkKind::kMlp: {
      policy::MlpUtilityConfig c;
      c.obs_dim = layout.flat_dim;
      c.num_agents = layout.num_agents;
      return [c] { return std::make_shared<policy::MlpUtilityImpl>(c); };
    }
    case NetworkKind::kHpn: {
      policy::HpnConfig c;
      c.entity_classes = layout.entity_classes;
      c.class_dims = layout.class_dims;
      return [c] { return std::make_shared<policy::HpnUtilityImpl>(c); };
    }
  }
  throw std::logic_error("unknown network kind");
}

learner::UtilityFactory SeededUtilityFactory(const RunConfig& c, const PolicyLayout& layout) {
  torch::manual_seed(seeds::InitialWeights(c.seed));
  return MakeUtilityFactory(c.policy, layout, c.seed);
}

policy::PolicyFactory MakePolicyFactory(const RunConfig& c, const PolicyLayout& layout) {
  if (c.learner.actor_critic_algorithm()) {
    const policy::ActorConfig a =
        learner::AgentActorConfig(ActorCriticOf(c, layout), layout.num_agents, layout.flat_dim);
    return [a] { return std::make_shared<policy::AgentPolicy>(policy::Actor(a)); };
  }
  const learner::UtilityFactory make = MakeUtilityFactory(c.policy, layout, c.seed);
  const bool nearest = c.policy.nearest_frame;
  return [make, nearest] { return std::make_shared<policy::AgentPolicy>(make(), nearest); };
}

std::unique_ptr<learner::Algorithm> MakeAlgorithm(const RunConfig& c, const PolicyLayout& layout,
                                                  const sim::Env& env) {
  if (c.learner.actor_critic_algorithm()) {
    torch::manual_seed(seeds::InitialWeights(c.seed));
    return std::make_unique<learner::ActorCritic>(ActorCriticOf(c, layout), env.num_agents(),
                                                  env.flat_obs_dim(), env.state_dim());
  }
  return std::make_unique<learner::Comix>(c.learner.comix, SeededUtilityFactory(c, layout),
                                          env.num_agents(), env.state_dim(), seeds::Comix(c.seed));
}

learner::EpisodeSpec EpisodeSpecOf(const sim::Env& env) {
  learner::EpisodeSpec s;
  s.num_agents = env.num_agents();
  s.episode_limit = env.config().episode_limit;
  s.state_dim = env.state_dim();
  s.num_entities = env.num_entities() - 1;
  s.flat_dim = env.flat_obs_dim();
  return s;
}

std::shared_ptr<policy::AgentPolicy> LoadRunPolicy(const RunConfig& config,
                                                   const std::filesystem::path& model) {
  const sim::Env env(config.env);
  auto net = MakePolicyFactory(config, MakePolicyLayout(env))();
  LoadModel(model, *net);
  net->module().eval();
  return net;
}

}  // namespace rdh::nodes
