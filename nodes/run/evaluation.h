#pragma once
// Greedy evaluation of a trained policy, and the rotation generalisation test: the same episodes
// (the evaluation world's seed) played as trained, on worlds turned about the origin by a random
// angle per episode, with body-frame observations (a random heading per agent: no compass), and
// with both. A rotation-invariant policy scores the same in every condition.
#include <filesystem>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "nodes/run/policy_input.h"
#include "nodes/run/run_config.h"
#include "policy/agent_policy.h"
#include "sim/env.h"

namespace rdh::nodes {

// Sets every agent's action (`actions`, one per agent) for the current state of `env`.
using ActFn = std::function<void(const sim::Env& env, std::span<sim::Vec2> actions)>;
// Sees the world after the reset (no actions) and after every step (the actions just taken),
// with the return so far.
using StepFn = std::function<void(const sim::Env& env, std::span<const sim::Vec2> actions,
                                  double return_so_far)>;

// One episode on `env`, every agent acting at once; its return.
double PlayEpisode(sim::Env& env, const ActFn& act, const StepFn& on_step = {});
// `policy` acting greedily (no autograd), through `builder`'s observation batch.
ActFn GreedyActor(policy::AgentPolicy& policy, policy::Cem& cem, ObsBatchBuilder& builder);
// PlayEpisode with GreedyActor.
double GreedyEpisode(sim::Env& env, policy::AgentPolicy& policy, policy::Cem& cem,
                     ObsBatchBuilder& builder, const StepFn& on_step = {});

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

// TSV: condition, episodes, mean, std, mean paired change against the first condition.
std::string RotationTable(const std::vector<ConditionResult>& results);

// Zero-shot transfer: a run's trained network acting in another task, e.g. a team of another
// size. The target is the run's own configuration with the `sim` section of `task_preset` (if
// given) and then `overrides`; the policy section (network, references, CEM) stays the run's.
RunConfig TransferConfig(const RunConfig& run, const std::string& task_preset,
                         const std::vector<std::string>& overrides);
// The run's network (trained weights from `model`, or with `untrained` a fresh one initialised as
// a run of the target task with the run's seed would start) built for the target task. Only
// networks whose weights are per entity class move to another task: RDHNet and HPN, with the
// same entity classes present. ConfigError says why otherwise (the MLP and the actors read the
// flat observation, whose size the team size sets).
std::shared_ptr<policy::AgentPolicy> LoadTransferPolicy(const RunConfig& run,
                                                        const RunConfig& target,
                                                        const std::filesystem::path& model,
                                                        bool untrained);
// `episodes` greedy episodes of `policy` in `config`'s evaluation world (the episodes its own
// runs are evaluated on), as the "world" condition of EvaluateRotations.
ConditionResult EvaluateGreedy(const RunConfig& config, policy::AgentPolicy& policy, int episodes,
                               const std::string& name);

}  // namespace rdh::nodes
