#include "sim/world.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace rdh::sim {
namespace {

EntityDef Disk(double radius, bool movable = true, bool collide = true, double max_speed = 0) {
  return {EntityKind::kAgent, radius, 1.0, movable, collide, max_speed, 1.0};
}

TEST(WorldTest, DampingIsAppliedBeforeTheForce) {
  World w(PhysicsConfig{}, {Disk(0.1)});
  w.state(0).vel = Vec2(1.0, 0.0);
  std::vector<Vec2> f{Vec2(2.0, 0.0)};
  w.Step(f);
  // v = 1 * (1 - 0.25) + 2 / 1 * 0.1 = 0.95 (force-then-damping would give 0.9); p = v * dt.
  EXPECT_DOUBLE_EQ(w.state(0).vel.x(), 0.95);
  EXPECT_DOUBLE_EQ(w.state(0).pos.x(), 0.095);
  EXPECT_DOUBLE_EQ(w.state(0).vel.y(), 0.0);
}

TEST(WorldTest, MassScalesTheAcceleration) {
  EntityDef heavy = Disk(0.1);
  heavy.mass = 4.0;
  World w(PhysicsConfig{}, {heavy});
  std::vector<Vec2> f{Vec2(0.0, 2.0)};
  w.Step(f);
  EXPECT_DOUBLE_EQ(w.state(0).vel.y(), 0.05);
}

TEST(WorldTest, SpeedIsClampedAfterTheForceBeforeThePosition) {
  World w(PhysicsConfig{}, {Disk(0.1, true, true, 1.0)});
  w.state(0).vel = Vec2(0.0, 2.0);
  std::vector<Vec2> f{Vec2(0.0, 1.0)};
  w.Step(f);
  // 2 * 0.75 + 0.1 = 1.6 -> clamped to 1.0; p = 1.0 * 0.1.
  EXPECT_DOUBLE_EQ(w.state(0).vel.norm(), 1.0);
  EXPECT_DOUBLE_EQ(w.state(0).pos.y(), 0.1);
}

TEST(WorldTest, ContactForceFollowsTheSoftplusFormula) {
  World w(PhysicsConfig{}, {Disk(0.1), Disk(0.2)});
  const double gap = 0.002;  // centres 0.3 + 0.002 apart: just outside contact, softplus regime
  w.state(0).pos = Vec2(0.0, 0.0);
  w.state(1).pos = Vec2(0.3 + gap, 0.0);
  const double k = 1e-3;
  const double expected = 100.0 * k * std::log(1.0 + std::exp(-gap / k));
  const Vec2 f = w.ContactForce(0, 1);
  EXPECT_NEAR(f.x(), -expected, 1e-12);  // pushes a away from b (towards -x)
  EXPECT_DOUBLE_EQ(f.y(), 0.0);
  EXPECT_EQ(w.ContactForce(1, 0), Vec2(-f));

  // Deep overlap: the penetration is linear (0.1 m -> 100 * 0.1 = 10 N).
  w.state(1).pos = Vec2(0.0, 0.2);
  EXPECT_NEAR(w.ContactForce(0, 1).norm(), 10.0, 1e-9);
}

TEST(WorldTest, ContactForcesAreEqualAndOpposite) {
  World w(PhysicsConfig{}, {Disk(0.15), Disk(0.15)});
  w.state(0).pos = Vec2(0.0, 0.0);
  w.state(1).pos = Vec2(0.1, 0.2);
  const Vec2 f = w.ContactForce(0, 1);
  std::vector<Vec2> none(2, Vec2::Zero());
  w.Step(none);
  EXPECT_NEAR((w.state(0).vel - f * 0.1).norm(), 0.0, 1e-12);
  EXPECT_NEAR((w.state(1).vel + f * 0.1).norm(), 0.0, 1e-12);
  EXPECT_GT(f.norm(), 1.0);
}

TEST(WorldTest, NonCollidingEntitiesExertNoForce) {
  World w(PhysicsConfig{}, {Disk(0.15), Disk(0.05, false, false)});  // an agent on a landmark
  w.state(0).pos = Vec2(0.01, 0.0);
  w.state(1).pos = Vec2(0.0, 0.0);
  std::vector<Vec2> none(2, Vec2::Zero());
  w.Step(none);
  EXPECT_EQ(w.state(0).vel, Vec2::Zero());
  EXPECT_EQ(w.state(1).pos, Vec2::Zero());
}

TEST(WorldTest, ImmovableEntitiesPushButNeverMove) {
  World w(PhysicsConfig{}, {Disk(0.15), Disk(0.2, false, true)});
  w.state(0).pos = Vec2(0.3, 0.0);
  w.state(1).pos = Vec2(0.0, 0.0);
  std::vector<Vec2> push{Vec2::Zero(), Vec2(5.0, 5.0)};  // a force on the obstacle is ignored
  w.Step(push);
  EXPECT_EQ(w.state(1).pos, Vec2::Zero());
  EXPECT_EQ(w.state(1).vel, Vec2::Zero());
  EXPECT_GT(w.state(0).vel.x(), 0.0);
}

TEST(WorldTest, CoincidentCentresGiveNoForceInsteadOfNaN) {
  World w(PhysicsConfig{}, {Disk(0.15), Disk(0.15)});
  std::vector<Vec2> none(2, Vec2::Zero());
  w.Step(none);
  EXPECT_TRUE(w.state(0).pos.allFinite());
  EXPECT_EQ(w.ContactForce(0, 1), Vec2::Zero());
}

TEST(WorldTest, SoftplusIsStableAtBothEnds) {
  EXPECT_DOUBLE_EQ(Softplus(1000.0), 1000.0);
  EXPECT_DOUBLE_EQ(Softplus(-1000.0), 0.0);
  EXPECT_NEAR(Softplus(0.0), std::log(2.0), 1e-15);
}

TEST(WorldTest, RejectsInvalidDefinitions) {
  EXPECT_THROW(World(PhysicsConfig{}, {Disk(0.0)}), std::invalid_argument);
  PhysicsConfig bad;
  bad.damping = 1.0;
  try {
    World w(bad, {Disk(0.1)});
    FAIL() << "damping 1 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "PhysicsConfig.damping must be in [0, 1), got 1");
  }
  World w(PhysicsConfig{}, {Disk(0.1)});
  std::vector<Vec2> two(2, Vec2::Zero());
  EXPECT_THROW(w.Step(two), std::invalid_argument);
}

}  // namespace
}  // namespace rdh::sim
