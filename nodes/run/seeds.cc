#include "nodes/run/seeds.h"

#include <torch/torch.h>

namespace rdh::nodes::seeds {

void SeedReferences(policy::AgentPolicy& policy, uint64_t seed) {
  if (policy::UtilityNet* u = policy.utility()) {
    if (auto* g = u->random_generator()) g->set_current_seed(seed);
  }
}

}  // namespace rdh::nodes::seeds
