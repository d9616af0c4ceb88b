#pragma once
// Hand-written policies that act from an agent's own observation only (so they run unchanged in
// body frame). They show that a task is solvable and drive the simulator before a learner exists.
#include "sim/env.h"

namespace rdh::sim {

// Navigation: every agent computes the same greedy assignment of agents to landmarks from the
// relative positions it sees (nearest free pair first) and steers to its landmark with a PD law.
// Predator-prey: each predator runs at the prey nearest to it.
Vec2 ScriptedAction(std::string_view scenario, const Observation& obs);

// Uniform in [-1, 1]^2.
Vec2 RandomAction(Rng& rng);

}  // namespace rdh::sim
