#pragma once
// Greedy evaluation of a trained policy, and the rotation generalisation test: the same episodes
// (the evaluation world's seed) played as trained, on worlds turned about the origin by a random
// angle per episode, with body-frame observations (a random heading per agent: no compass), and
// with both. A rotation-invariant policy scores the same in every condition.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "nodes/policy_input.h"
#include "nodes/run_config.h"
#include "policy/agent_policy.h"
#include "sim/env.h"

namespace rdh::nodes {

// One greedy episode of `policy` on `env` (every agent acts at once); its return.
double GreedyEpisode(sim::Env& env, policy::AgentPolicy& policy, policy::Cem& cem,
                     ObsBatchBuilder& builder);

struct RotationCondition {
  std::string name;  // world | rotated | body | rotated_body
  bool rotate_world = false;
  sim::ObservationFrame frame = sim::ObservationFrame::kWorld;
};
std::vector<RotationCondition> RotationConditions();

struct ConditionResult {
  RotationCondition condition;
  std::vector<double> returns;  // one per episode, the same episodes in every condition
  double mean = 0, std = 0;
};

// Plays `episodes` greedy episodes under every condition; the policy's random draws (CEM, RDHNet
// references) restart from the same seeds in each.
std::vector<ConditionResult> EvaluateRotations(const RunConfig& config, policy::AgentPolicy& policy,
                                               int episodes);

// The policy of a run folder (config.yaml + model.rdhw); throws RunFolderError naming the file.
std::shared_ptr<policy::AgentPolicy> LoadRunPolicy(const RunConfig& config,
                                                   const std::filesystem::path& model);

// TSV: condition, episodes, mean, std, mean paired change against the first condition.
std::string RotationTable(const std::vector<ConditionResult>& results);

}  // namespace rdh::nodes
