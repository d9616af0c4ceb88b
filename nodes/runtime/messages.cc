#include "nodes/runtime/messages.h"

#include <algorithm>
#include <cmath>

namespace rdh::nodes {

// The simulator's entity kinds are the message's (Entity.msg's KIND_ constants).
static_assert(static_cast<int>(sim::EntityKind::kAgent) ==
              rdhnet_msgs_msg_Entity_Constants_KIND_AGENT);
static_assert(static_cast<int>(sim::EntityKind::kPrey) ==
              rdhnet_msgs_msg_Entity_Constants_KIND_PREY);
static_assert(static_cast<int>(sim::EntityKind::kLandmark) ==
              rdhnet_msgs_msg_Entity_Constants_KIND_LANDMARK);
static_assert(static_cast<int>(sim::EntityKind::kObstacle) ==
              rdhnet_msgs_msg_Entity_Constants_KIND_OBSTACLE);

void ToMessage(const sim::Observation& obs, std::vector<msg::ObservedEntity>& out) {
  out.resize(obs.others.size());
  for (size_t j = 0; j < out.size(); ++j) {
    const sim::ObservedEntity& o = obs.others[j];
    out[j] = {static_cast<uint8_t>(o.kind), static_cast<float>(o.pos.x()),
              static_cast<float>(o.pos.y()), static_cast<float>(o.vel.x()),
              static_cast<float>(o.vel.y())};
  }
}

std::string CheckObservation(const msg::Observation& o, int agent, const PolicyLayout& layout,
                             size_t flat_dim) {
  const size_t e = static_cast<size_t>(layout.num_entities);
  if (o.agent != static_cast<uint32_t>(agent))
    return "agent " + std::to_string(o.agent) + "'s observation";
  if (o.others._length != e) {
    return std::to_string(o.others._length) + " entities where the task has " + std::to_string(e);
  }
  if (o.flat._length != 0 && o.flat._length != flat_dim) {
    return std::to_string(o.flat._length) + " flat values where the task has " +
           std::to_string(flat_dim);
  }
  if (o.own_position._length != 0 && o.own_position._length != 2)
    return "a position of " + std::to_string(o.own_position._length) + " values";
  bool finite = std::isfinite(o.own_velocity[0]) && std::isfinite(o.own_velocity[1]);
  for (uint32_t j = 0; j < o.others._length && finite; ++j) {
    const msg::ObservedEntity& x = o.others._buffer[j];
    finite = std::isfinite(x.x) && std::isfinite(x.y) && std::isfinite(x.vx) && std::isfinite(x.vy);
  }
  for (uint32_t j = 0; j < o.own_position._length && finite; ++j)
    finite = std::isfinite(o.own_position._buffer[j]);
  if (!finite) return "a value that is not finite";
  for (size_t j = 0; j < e; ++j) {
    const int expected = static_cast<int>(layout.class_kinds[layout.entity_classes[j]]);
    if (o.others._buffer[j].kind != expected) {
      return "entity " + std::to_string(j) + " of kind " +
             std::to_string(o.others._buffer[j].kind) + " where the task has kind " +
             std::to_string(expected);
    }
  }
  return "";
}

void FromMessage(const msg::Observation& o, sim::Observation& obs, std::span<float> flat) {
  obs.own_vel = sim::Vec2(o.own_velocity[0], o.own_velocity[1]);
  obs.own_pos = o.own_position._length == 2
                    ? sim::Vec2(o.own_position._buffer[0], o.own_position._buffer[1])
                    : sim::Vec2::Zero();
  obs.others.resize(o.others._length);
  for (size_t j = 0; j < obs.others.size(); ++j) {
    const msg::ObservedEntity& x = o.others._buffer[j];
    obs.others[j].kind = static_cast<sim::EntityKind>(x.kind);
    obs.others[j].pos = sim::Vec2(x.x, x.y);
    obs.others[j].vel = sim::Vec2(x.vx, x.vy);
  }
  if (o.flat._length == flat.size())
    std::copy(o.flat._buffer, o.flat._buffer + o.flat._length, flat.begin());
}

std::string CheckAction(const msg::Action& a, int agent) {
  if (a.agent != static_cast<uint32_t>(agent))
    return "agent " + std::to_string(a.agent) + "'s action";
  if (!std::isfinite(a.force[0]) || !std::isfinite(a.force[1])) return "a force that is not finite";
  return "";
}

}  // namespace rdh::nodes
