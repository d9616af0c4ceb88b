#pragma once
// The configuration of a run, read strictly from a YAML preset (config/*.yaml) plus --set
// overrides. Sections: `seed`, `sim`, `policy`, `learner`, `runtime`; every key is declared once
// in nodes/run/config_keys.cc (docs/configuration.md lists them).
#include <string>
#include <utility>
#include <vector>

#include "learner/actor_critic.h"
#include "learner/comix.h"
#include "nodes/run/yaml_section.h"
#include "policy/cem.h"
#include "policy/rdhnet.h"
#include "sim/env.h"

namespace rdh::nodes {

enum class NetworkKind { kRdhNet, kMlp, kHpn };
std::string_view NetworkKindName(NetworkKind k);

// comix (QMIX mixer) | covdn (sum mixer): a utility maximised by CEM (policy.network any);
// facmac | maddpg | iddpg: a deterministic actor (policy.network: mlp, or rdhnet for RDHNet's
// equivariant actor, policy::ActorImpl).
enum class Algorithm { kComix, kCovdn, kFacmac, kMaddpg, kIddpg };
// Each algorithm with its name in configurations (learner.algorithm), in this order.
const std::vector<std::pair<Algorithm, std::string>>& AlgorithmNames();
std::string AlgorithmName(Algorithm a);
bool IsActorCritic(Algorithm a);

// The agent network and how it acts.
struct PolicySection {
  NetworkKind network = NetworkKind::kRdhNet;
  policy::ReferenceMode references = policy::ReferenceMode::kRandom;  // RDHNet
  int num_references = 3;  // K for nearest / random (RDHNet)
  // RDHNet: velocity of landmarks and obstacles in the pair features, 0, relative to the agent
  // (-own_vel, the authors' input) or only that direction, times static_velocity_scale (see
  // docs/reproducing.md, "RDHNet's input").
  policy::StaticVelocity static_velocity = policy::StaticVelocity::kZero;
  double static_velocity_scale = 1.0;
  bool authors_compat = false;  // RDHNet: the authors' raw relative velocity and action ReLU
  bool fold_head = true;        // RDHNet: policy::RdhNetConfig::fold_head (training arithmetic)
  policy::CemConfig cem;        // acting and the learner's targets
  bool nearest_frame = false;   // CEM draws candidates in the nearest entity's frame
  // The MLP actor's squash (actor-critic algorithms; policy.network mlp): the box (tanh per
  // component) or the unit disk (tanh of the length). RDHNet's actor is always the disk.
  policy::CemSquash actor_squash = policy::CemSquash::kBox;
};

// The training algorithm, its schedule and its outputs.
struct LearnerSection {
  Algorithm algorithm = Algorithm::kComix;
  learner::ComixConfig comix;  // optimiser, gamma, targets (mixer set from the algorithm)
  // The keys it shares with comix are copied from there once read; critic_lr and action_reg are
  // its own.
  learner::ActorCriticConfig actor_critic;
  bool actor_critic_algorithm() const { return IsActorCritic(algorithm); }
  // FACMAC and IDDPG: the per-agent critic Q_i(o_i, a_i), an MLP or RDHNet's invariant utility
  // (with the policy section's RDHNet settings). MADDPG's critic is always the central MLP.
  NetworkKind critic = NetworkKind::kMlp;
  int batch_size = 32;                  // episodes per gradient step
  int buffer_size = 5000;               // episodes kept
  int64_t t_max = 500000;               // env steps of training
  int64_t eval_interval = 2000;         // env steps between greedy evaluations
  int eval_episodes = 10;               // episodes per evaluation
  int64_t checkpoint_interval = 20000;  // env steps between checkpoints (and one at the end)
  int threads = 1;                      // torch threads
};

// The distributed runtime (sim_node, agent_node, learner_node over DDS).
struct RuntimeSection {
  std::string ns;              // ROS 2 namespace of every topic: rt/<ns>/agent_0/... ("" = none)
  int step_timeout_ms = 1000;  // how long the simulator waits for an agent's action
  int weights_interval = 1;    // gradient steps between weight publications
  int max_episode_lag = 1;     // training episodes the simulator may run ahead of the learner
  bool ros_graph = true;       // publish ros_discovery_info: the processes as ROS 2 nodes
  double step_hz = 0;          // [Hz] the simulator's step rate, at most; 0: as fast as the
                               // agents answer (10 = real time for dt 0.1 s: a robot's loop)
};

struct RunConfig {
  std::string source;  // the file it was read from
  uint64_t seed = 0;   // master seed of the run (the simulator's RNG is seeded from it)
  sim::EnvConfig env;
  PolicySection policy;
  LearnerSection learner;
  RuntimeSection runtime;
};

// Throws ConfigError naming the file, key, rule and value for every mistake, before anything runs.
RunConfig LoadRunConfig(const std::string& path, const std::vector<std::string>& overrides = {});
RunConfig ParseRunConfig(const std::string& yaml_text, const std::string& source,
                         const std::vector<std::string>& overrides = {});

// The evaluation world: the training world's config on its own RNG stream, so evaluations never
// shift the training episodes (the in-process trainer and the DDS simulator both use it).
sim::EnvConfig EvaluationEnvConfig(const RunConfig& config);

// The resolved configuration as YAML (every value, defaults included); parses back to the same.
std::string ToYaml(const RunConfig& config);

}  // namespace rdh::nodes
