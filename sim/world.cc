#include "sim/world.h"

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include "sim/check.h"

namespace rdh::sim {

std::string_view EntityKindName(EntityKind kind) {
  switch (kind) {
    case EntityKind::kAgent:
      return "agent";
    case EntityKind::kPrey:
      return "prey";
    case EntityKind::kLandmark:
      return "landmark";
    case EntityKind::kObstacle:
      return "obstacle";
  }
  return "unknown";
}

void EntityDef::Validate() const {
  Require(std::isfinite(radius) && radius > 0, "EntityDef.radius must be > 0", radius);
  Require(std::isfinite(mass) && mass > 0, "EntityDef.mass must be > 0", mass);
  Require(std::isfinite(max_speed) && max_speed >= 0, "EntityDef.max_speed must be >= 0",
          max_speed);
  Require(std::isfinite(accel) && accel >= 0, "EntityDef.accel must be >= 0", accel);
}

void PhysicsConfig::Validate() const {
  Require(std::isfinite(dt) && dt > 0, "PhysicsConfig.dt must be > 0", dt);
  Require(damping >= 0 && damping < 1, "PhysicsConfig.damping must be in [0, 1)", damping);
  Require(std::isfinite(contact_force) && contact_force >= 0,
          "PhysicsConfig.contact_force must be >= 0", contact_force);
  Require(std::isfinite(contact_margin) && contact_margin > 0,
          "PhysicsConfig.contact_margin must be > 0", contact_margin);
}

double Softplus(double x) { return x > 0 ? x + std::log1p(std::exp(-x)) : std::log1p(std::exp(x)); }

World::World(const PhysicsConfig& physics, std::vector<EntityDef> defs)
    : physics_(physics), defs_(std::move(defs)), states_(defs_.size()), total_(defs_.size()) {
  physics_.Validate();
  for (const auto& d : defs_) d.Validate();
}

Vec2 World::ContactForce(int a, int b) const {
  const Vec2 delta = states_[a].pos - states_[b].pos;
  const double dist = delta.norm();
  if (dist == 0.0) return Vec2::Zero();
  const double dist_min = defs_[a].radius + defs_[b].radius;
  const double k = physics_.contact_margin;
  const double penetration = k * Softplus(-(dist - dist_min) / k);
  return physics_.contact_force * penetration / dist * delta;
}

void World::Step(std::span<const Vec2> forces) {
  if (static_cast<int>(forces.size()) != size()) {
    throw std::invalid_argument("World::Step forces must have one entry per entity (" +
                                std::to_string(size()) + "), got " + std::to_string(forces.size()));
  }
  const int n = size();
  for (int i = 0; i < n; ++i) total_[i] = defs_[i].movable ? forces[i] : Vec2::Zero();
  // Contact forces over unordered pairs, as MPE's apply_environment_force.
  for (int a = 0; a < n; ++a) {
    if (!defs_[a].collide) continue;
    for (int b = a + 1; b < n; ++b) {
      if (!defs_[b].collide || (!defs_[a].movable && !defs_[b].movable)) continue;
      const Vec2 f = ContactForce(a, b);
      if (defs_[a].movable) total_[a] += f;
      if (defs_[b].movable) total_[b] -= f;
    }
  }
  const double keep = 1.0 - physics_.damping;
  for (int i = 0; i < n; ++i) {
    const EntityDef& d = defs_[i];
    if (!d.movable) continue;
    EntityState& s = states_[i];
    s.vel *= keep;
    s.vel += total_[i] / d.mass * physics_.dt;
    if (d.max_speed > 0) {
      const double speed = s.vel.norm();
      if (speed > d.max_speed) s.vel *= d.max_speed / speed;
    }
    s.pos += s.vel * physics_.dt;
  }
}

uint64_t World::Hash() const {
  uint64_t h = 0xcbf29ce484222325ULL;
  auto mix = [&h](double v) {
    unsigned char bytes[sizeof(double)];
    std::memcpy(bytes, &v, sizeof v);
    for (unsigned char c : bytes) {
      h ^= c;
      h *= 0x100000001b3ULL;
    }
  };
  for (const auto& s : states_) {
    mix(s.pos.x());
    mix(s.pos.y());
    mix(s.vel.x());
    mix(s.vel.y());
  }
  return h;
}

}  // namespace rdh::sim
