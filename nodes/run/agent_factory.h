#pragma once
// Builds the configured agent network and algorithm for a task, or loads a trained network.
#include <filesystem>
#include <memory>

#include "learner/actor_critic.h"
#include "learner/comix.h"
#include "learner/replay_buffer.h"
#include "nodes/run/policy_input.h"
#include "nodes/run/run_config.h"

namespace rdh::nodes {

// Each call returns a freshly initialised network (weights drawn from torch's global generator).
learner::UtilityFactory MakeUtilityFactory(const PolicySection& policy, const PolicyLayout& layout,
                                           uint64_t seed);

// The run's factory with torch's generator seeded from config.seed first, so the in-process
// trainer and the DDS learner start from the same initial weights.
learner::UtilityFactory SeededUtilityFactory(const RunConfig& config, const PolicyLayout& layout);

// The policy an agent process runs for this configuration: the utility (with CEM) or the actor.
policy::PolicyFactory MakePolicyFactory(const RunConfig& config, const PolicyLayout& layout);

// The configured algorithm (learner.algorithm), torch's generator seeded from config.seed first:
// the in-process trainer and the DDS learner start from the same weights.
std::unique_ptr<learner::Algorithm> MakeAlgorithm(const RunConfig& config,
                                                  const PolicyLayout& layout, const sim::Env& env);

// The replay layout of a task.
learner::EpisodeSpec EpisodeSpecOf(const sim::Env& env);

// The policy of a run folder (config.yaml + model.rdhw); throws RunFolderError naming the file.
std::shared_ptr<policy::AgentPolicy> LoadRunPolicy(const RunConfig& config,
                                                   const std::filesystem::path& model);

}  // namespace rdh::nodes
