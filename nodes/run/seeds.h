#pragma once
// Every random stream of a run, derived from its one `seed`, in one table: no two streams share a
// seed, and a stream is the same in every process that draws it (the in-process trainer, the
// three DDS processes, rdh_evaluate, rdh_render, the latent analysis). Changing a line changes
// every recorded run's log. Streams inside the libraries: the training world's own (sim::Env,
// from EnvConfig::seed = seed, with its frame stream), RDHNet's reference stream at construction
// (RdhNetConfig::seed = seed, re-seeded by SeedReferences when acting), COMIX's target/online
// reference streams (learner/comix.cc, from Comix's seed below).
#include <cstdint>

#include "policy/agent_policy.h"

namespace rdh::nodes::seeds {

// The initial weights: torch's global generator is seeded with this before a network is built.
inline uint64_t InitialWeights(uint64_t seed) { return seed; }
// The evaluation world (its episodes differ from the training world's).
inline uint64_t EvaluationEnv(uint64_t seed) { return seed ^ 0x9e3779b97f4a7c15ULL; }
// The replay buffer's batch sampling.
inline uint64_t Replay(uint64_t seed) { return seed + 1; }
// COMIX's CEM over the target network's actions and its reference streams.
inline uint64_t Comix(uint64_t seed) { return seed + 2; }
// The in-process acting CEM and exploration noise (also evaluation and rendering's CEM).
inline uint64_t Acting(uint64_t seed) { return seed + 3; }
// One agent process's CEM and exploration noise.
inline uint64_t AgentActing(uint64_t seed, int agent) { return seed * 1000003 + 17 + agent; }
// RDHNet's random reference draws when acting (in process: agent 0's stream).
inline uint64_t References(uint64_t seed, int agent = 0) { return seed * 7919 + agent; }
// rdh_rollout's random actions (--policy random).
inline uint64_t RandomActions(uint64_t seed) { return seed ^ 0x5eed; }
// RDHNet as the actor-critic's critic: its random references (learner.critic: rdhnet).
inline uint64_t CriticReferences(uint64_t seed) { return seed ^ 0xc417ULL; }

// Seeds `policy`'s reference stream (a no-op for networks that draw none).
void SeedReferences(policy::AgentPolicy& policy, uint64_t seed);

}  // namespace rdh::nodes::seeds
