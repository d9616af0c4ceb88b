#pragma once
// Builds the configured agent network for a task.
#include "learner/comix.h"
#include "nodes/policy_input.h"
#include "nodes/run_config.h"

namespace rdh::nodes {

// Each call returns a freshly initialised network (weights drawn from torch's global generator).
learner::UtilityFactory MakeUtilityFactory(const PolicySection& policy, const PolicyLayout& layout,
                                           uint64_t seed);

}  // namespace rdh::nodes
