#pragma once
// Between the simulator's types and the wire, and what the runtime refuses: an agent's
// observation and action as messages, and the checks a received one must pass before it is used
// (a message from the network is rejected and counted, never acted on). The simulator writes with
// ToMessage; an agent checks with CheckObservation and reads with FromMessage; the simulator
// checks an action with CheckAction.
#include <span>
#include <string>
#include <vector>

#include "nodes/dds/msgs.h"
#include "nodes/run/policy_input.h"
#include "sim/env.h"

namespace rdh::nodes {

// `obs`'s other entities as the message carries them (kind, x, y, vx, vy), into `out`.
void ToMessage(const sim::Observation& obs, std::vector<msg::ObservedEntity>& out);

// Why agent `agent` of a task laid out as `layout` (flat vectors of `flat_dim` values) must not
// act on `o`, or "" when it may: another agent's observation, a wrong entity count, a flat vector
// or position of the wrong length, a value that is not finite, or an entity of another kind than
// the task has in its place (the network would read it as that class).
std::string CheckObservation(const msg::Observation& o, int agent, const PolicyLayout& layout,
                             size_t flat_dim);

// A checked observation as the simulator's type (absolute position 0 when not sent), its flat
// vector into `flat` when sent (left as it is otherwise).
void FromMessage(const msg::Observation& o, sim::Observation& obs, std::span<float> flat);

// Why the simulator must not apply `a` as agent `agent`'s action, or "": another agent's, or a
// force that is not finite.
std::string CheckAction(const msg::Action& a, int agent);

}  // namespace rdh::nodes
