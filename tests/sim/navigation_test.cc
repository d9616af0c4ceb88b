#include "sim/navigation.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rdh::sim {
namespace {

World MakeWorld(const Scenario& s) { return World(PhysicsConfig{}, s.entities()); }

// Agents 0..2 then landmarks 3..5.
void Place(World& w, std::initializer_list<Vec2> positions) {
  int i = 0;
  for (const Vec2& p : positions) w.state(i++).pos = p;
}

TEST(NavigationTest, EntitiesFollowTheSpec) {
  Navigation nav(ScenarioParams{.num_agents = 4, .num_obstacles = 2});
  ASSERT_EQ(nav.entities().size(), 10u);
  EXPECT_EQ(nav.CountOf(EntityKind::kAgent), 4);
  EXPECT_EQ(nav.CountOf(EntityKind::kLandmark), 4);
  EXPECT_EQ(nav.CountOf(EntityKind::kObstacle), 2);
  const EntityDef& agent = nav.entities()[0];
  EXPECT_EQ(agent.radius, 0.15);
  EXPECT_EQ(agent.accel, 5.0);
  EXPECT_EQ(agent.max_speed, 0.0);
  EXPECT_TRUE(agent.collide);
  const EntityDef& landmark = nav.entities()[4];
  EXPECT_EQ(landmark.radius, 0.05);
  EXPECT_FALSE(landmark.collide);
  EXPECT_FALSE(landmark.movable);
  const EntityDef& obstacle = nav.entities()[9];
  EXPECT_EQ(obstacle.radius, 0.2);
  EXPECT_TRUE(obstacle.collide);
  EXPECT_FALSE(obstacle.movable);
}

TEST(NavigationTest, AuthorsRewardCountsAgentZeroItself) {
  Navigation nav(ScenarioParams{.num_agents = 3});
  World w = MakeWorld(nav);
  Place(w, {Vec2(0, 0), Vec2(1, 0), Vec2(0, 1), Vec2(0, 0.5), Vec2(2, 0), Vec2(-1, -1)});
  // Landmark distances to the nearest agent: 0.5, 1, sqrt(2); agent 0 touches only itself.
  EXPECT_NEAR(nav.Reward(w), -(0.5 + 1.0 + std::sqrt(2.0)) - 1.0, 1e-12);
  w.state(1).pos = Vec2(0.2, 0.0);  // now touching agent 0 (0.2 < 0.3)
  EXPECT_NEAR(nav.Reward(w), -(0.5 + 1.8 + std::sqrt(2.0)) - 2.0, 1e-12);
  w.state(1).pos = Vec2(-0.1, 1.1);  // touching agent 2 but not agent 0: not counted
  EXPECT_NEAR(nav.Reward(w), -(0.5 + 2.0 + std::sqrt(2.0)) - 1.0, 1e-12);
}

TEST(NavigationTest, PairsRewardCountsEveryCollidingPairOnce) {
  Navigation nav(
      ScenarioParams{.num_agents = 3, .num_obstacles = 1, .reward = NavigationReward::kPairs});
  World w = MakeWorld(nav);
  Place(w, {Vec2(0, 0), Vec2(0.2, 0), Vec2(0.1, 0.25), Vec2(0, 0), Vec2(0.2, 0), Vec2(0.1, 0.25)});
  w.state(6).pos = Vec2(5, 5);  // obstacle far away
  // Landmarks sit on the agents; pairs (0,1), (0,2), (1,2) all closer than 0.3.
  EXPECT_NEAR(nav.Reward(w), -3.0, 1e-12);
  w.state(6).pos = Vec2(0.1, -0.2);  // obstacle touching agents 0 and 1 (dist < 0.35), not 2
  EXPECT_NEAR(nav.Reward(w), -5.0, 1e-12);
}

TEST(NavigationTest, ResetDrawsInsideTheSpecBoxesAtRest) {
  Navigation nav(ScenarioParams{.num_agents = 5, .num_obstacles = 5});
  World w = MakeWorld(nav);
  Rng rng(11);
  for (int episode = 0; episode < 200; ++episode) {
    nav.Reset(w.states(), rng);
    for (int i = 0; i < w.size(); ++i) {
      const double half = w.def(i).kind == EntityKind::kObstacle ? 0.9 : 1.0;
      ASSERT_LE(w.state(i).pos.cwiseAbs().maxCoeff(), half);
      ASSERT_EQ(w.state(i).vel, Vec2::Zero());
    }
  }
}

TEST(NavigationTest, RejectsBadParameters) {
  try {
    Navigation nav(ScenarioParams{.num_agents = 0});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "ScenarioParams.num_agents must be >= 1, got 0");
  }
  EXPECT_THROW(Navigation(ScenarioParams{.num_obstacles = -2}), std::invalid_argument);
}

}  // namespace
}  // namespace rdh::sim
