#pragma once
// The 2-D particle world with the physics of the original multi-agent particle environment (MPE).
// It knows entities, forces and integration; what the entities mean (agents, targets, prey) and
// how they are rewarded belongs to a Scenario.
#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

namespace rdh::sim {

using Vec2 = Eigen::Vector2d;

// What an entity is. In an agent's observation kAgent means "another learning agent" (an ally).
enum class EntityKind : uint8_t { kAgent = 0, kPrey = 1, kLandmark = 2, kObstacle = 3 };
inline constexpr int kNumEntityKinds = 4;
std::string_view EntityKindName(EntityKind kind);

// The constant description of one entity.
struct EntityDef {
  EntityKind kind = EntityKind::kAgent;
  double radius = 0.05;    // [m] > 0
  double mass = 1.0;       // [kg] > 0
  bool movable = true;     // integrated by the physics; immovable entities never move
  bool collide = true;     // takes part in contact forces (both entities of a pair must collide)
  double max_speed = 0.0;  // [m/s]; 0 means unlimited
  double accel = 1.0;      // [N] force per unit action component (MPE "sensitivity")

  void Validate() const;  // throws std::invalid_argument
};

// The mutable part of one entity.
struct EntityState {
  Vec2 pos = Vec2::Zero();  // [m] world axes
  Vec2 vel = Vec2::Zero();  // [m/s] world axes
};

struct PhysicsConfig {
  double dt = 0.1;               // [s] > 0, time step
  double damping = 0.25;         // [0, 1), fraction of velocity lost per step
  double contact_force = 100.0;  // [N] >= 0, contact stiffness
  double contact_margin = 1e-3;  // [m] > 0, softness k of the softplus penetration

  void Validate() const;  // throws std::invalid_argument
};

class World {
 public:
  World(const PhysicsConfig& physics, std::vector<EntityDef> defs);

  int size() const { return static_cast<int>(defs_.size()); }
  const PhysicsConfig& physics() const { return physics_; }
  const EntityDef& def(int i) const { return defs_[i]; }
  const std::vector<EntityDef>& defs() const { return defs_; }
  const EntityState& state(int i) const { return states_[i]; }
  EntityState& state(int i) { return states_[i]; }
  std::span<EntityState> states() { return states_; }
  std::span<const EntityState> states() const { return states_; }

  // Advances one step. `forces[i]` is the control force on entity i in world axes [N] (already
  // scaled by its accel; ignored for immovable entities). Order (original MPE): contact forces are
  // added, then v <- v*(1-damping); v <- v + F/m*dt; |v| clamped to max_speed; p <- p + v*dt.
  void Step(std::span<const Vec2> forces);

  // Contact force on a from b (b receives the opposite): 100 * (pa-pb)/d * k*softplus(-(d-dmin)/k).
  // Zero when the centres coincide (no direction to push along).
  Vec2 ContactForce(int a, int b) const;

  // FNV-1a over the bytes of every position and velocity: equal hashes mean equal worlds.
  uint64_t Hash() const;

 private:
  PhysicsConfig physics_;
  std::vector<EntityDef> defs_;
  std::vector<EntityState> states_;
  std::vector<Vec2> total_;  // scratch: per-entity total force of the current step
};

// Numerically stable log(1 + exp(x)).
double Softplus(double x);

}  // namespace rdh::sim
