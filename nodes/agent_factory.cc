#include "nodes/agent_factory.h"

#include <torch/torch.h>

#include "policy/hpn.h"
#include "policy/mlp.h"
#include "policy/rdhnet.h"

namespace rdh::nodes {

learner::UtilityFactory MakeUtilityFactory(const PolicySection& p, const PolicyLayout& layout,
                                           uint64_t seed) {
  switch (p.network) {
    case NetworkKind::kRdhNet: {
      policy::RdhNetConfig c;
      c.entity_classes = layout.entity_classes;
      c.references = p.references;
      c.num_references = p.num_references;
      c.authors_compat = p.authors_compat;
      c.seed = seed;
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
  torch::manual_seed(c.seed);  // initial weights
  return MakeUtilityFactory(c.policy, layout, c.seed);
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

}  // namespace rdh::nodes
