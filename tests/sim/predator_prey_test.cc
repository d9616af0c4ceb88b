#include "sim/predator_prey.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace rdh::sim {
namespace {

constexpr double kCapture = PredatorPrey::kPredatorRadius + PredatorPrey::kPreyRadius;

TEST(PredatorPreyTest, PaperTableOfPreyAndObstacles) {
  for (auto [n, prey, obstacles] : {std::tuple{3, 1, 2}, {6, 2, 4}, {9, 3, 6}}) {
    PredatorPrey pp(ScenarioParams{.num_agents = n});
    EXPECT_EQ(pp.num_prey(), prey);
    EXPECT_EQ(pp.num_obstacles(), obstacles);
    EXPECT_EQ(pp.CountOf(EntityKind::kAgent), n);
    EXPECT_EQ(pp.CountOf(EntityKind::kPrey), prey);
    EXPECT_EQ(pp.CountOf(EntityKind::kObstacle), obstacles);
  }
  PredatorPrey pp(ScenarioParams{.num_agents = 3});
  EXPECT_EQ(pp.entities()[0].radius, 0.075);
  EXPECT_EQ(pp.entities()[0].max_speed, 1.0);
  EXPECT_EQ(pp.entities()[0].accel, 3.0);
  EXPECT_EQ(pp.entities()[3].radius, 0.05);
  EXPECT_EQ(pp.entities()[3].max_speed, 1.3);
  EXPECT_EQ(pp.entities()[3].accel, 1.0);
  EXPECT_EQ(pp.entities()[4].radius, 0.2);
}

TEST(PredatorPreyTest, RewardCountsEverySimultaneousCapture) {
  PredatorPrey pp(ScenarioParams{.num_agents = 3, .num_prey = 2, .num_obstacles = 0});
  World w(PhysicsConfig{}, pp.entities());
  w.state(3).pos = Vec2(0, 0);       // prey 0
  w.state(4).pos = Vec2(5, 5);       // prey 1
  w.state(0).pos = Vec2(0.1, 0);     // touches prey 0
  w.state(1).pos = Vec2(0, -0.12);   // touches prey 0
  w.state(2).pos = Vec2(5.05, 5.0);  // touches prey 1
  EXPECT_DOUBLE_EQ(pp.Reward(w), 30.0);
  w.state(1).pos = Vec2(0, -0.13);  // just outside 0.125
  EXPECT_DOUBLE_EQ(pp.Reward(w), 20.0);
  w.state(1).pos = Vec2(5.0, 5.1);  // a second predator on prey 1
  EXPECT_DOUBLE_EQ(pp.Reward(w), 30.0);
  w.state(2).pos = Vec2(0.05, 0.05);  // prey 0 now has two predators, prey 1 one
  EXPECT_DOUBLE_EQ(pp.Reward(w), 30.0);
}

// Replays the heuristic's 100 draws from a copy of the generator and checks its choice.
TEST(PredatorPreyTest, PreyPicksTheBestFreeCandidate) {
  PredatorPrey pp(ScenarioParams{.num_agents = 6, .num_prey = 1, .num_obstacles = 0});
  World w(PhysicsConfig{}, pp.entities());
  Rng placement(5), rng(17);
  int cases_with_exclusions = 0;
  for (int trial = 0; trial < 300; ++trial) {
    w.state(6).pos = Vec2(placement.Uniform(-1, 1), placement.Uniform(-1, 1));
    for (int p = 0; p < 6; ++p) {
      w.state(p).pos =
          w.state(6).pos + Vec2(placement.Uniform(-0.8, 0.8), placement.Uniform(-0.8, 0.8));
    }
    Rng replay = rng;
    const Vec2 force = pp.PreyForce(w, 6, rng);
    ASSERT_LE(force.norm(), 1.0);
    int closest = 0;
    for (int p = 1; p < 6; ++p) {
      if ((w.state(p).pos - w.state(6).pos).norm() <
          (w.state(closest).pos - w.state(6).pos).norm()) {
        closest = p;
      }
    }
    double best = -std::numeric_limits<double>::infinity();
    Vec2 expected = Vec2::Zero();
    int excluded = 0;
    for (int c = 0; c < PredatorPrey::kPreyCandidates; ++c) {
      const double r = std::sqrt(replay.Uniform());
      const double a = 2 * std::numbers::pi * replay.Uniform();
      const Vec2 point(r * std::cos(a), r * std::sin(a));
      const Vec2 target = w.state(6).pos + point;
      bool free = true;
      for (int p = 0; p < 6; ++p) free &= (target - w.state(p).pos).norm() >= kCapture;
      if (!free) {
        ++excluded;
        continue;
      }
      const double score = (target - w.state(closest).pos).norm();
      if (score > best) {
        best = score;
        expected = point;
      }
    }
    cases_with_exclusions += excluded > 0;
    ASSERT_EQ(force, expected) << "trial " << trial;
    const Vec2 target = w.state(6).pos + force;
    for (int p = 0; p < 6; ++p) ASSERT_GE((target - w.state(p).pos).norm(), kCapture);
  }
  EXPECT_GT(cases_with_exclusions, 10);  // the exclusion rule was exercised
}

TEST(PredatorPreyTest, PreyStandsStillWhenEveryCandidateIsCovered) {
  // 15 x 15 predators 0.15 apart cover the unit disk around the prey: every point is within
  // 0.15 * sqrt(2) / 2 = 0.106 < 0.125 of a predator.
  const int side = 15;
  PredatorPrey pp(ScenarioParams{.num_agents = side * side, .num_prey = 1, .num_obstacles = 0});
  World w(PhysicsConfig{}, pp.entities());
  for (int i = 0; i < side; ++i) {
    for (int j = 0; j < side; ++j)
      w.state(i * side + j).pos = Vec2(-1.05 + 0.15 * i, -1.05 + 0.15 * j);
  }
  w.state(side * side).pos = Vec2(0.0, 0.0);
  Rng rng(3);
  for (int k = 0; k < 10; ++k) EXPECT_EQ(pp.PreyForce(w, side * side, rng), Vec2::Zero());
}

TEST(PredatorPreyTest, ResetDrawsInsideTheSpecBoxes) {
  PredatorPrey pp(ScenarioParams{.num_agents = 6});
  World w(PhysicsConfig{}, pp.entities());
  Rng rng(2);
  for (int e = 0; e < 200; ++e) {
    pp.Reset(w.states(), rng);
    for (int i = 0; i < w.size(); ++i) {
      const double half = w.def(i).kind == EntityKind::kObstacle ? 0.9 : 1.0;
      ASSERT_LE(w.state(i).pos.cwiseAbs().maxCoeff(), half);
    }
  }
}

TEST(PredatorPreyTest, RejectsBadParameters) {
  try {
    PredatorPrey pp(ScenarioParams{.num_agents = 3, .num_prey = 0});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "ScenarioParams.num_prey must be >= 1 (or -1: default), got 0");
  }
}

}  // namespace
}  // namespace rdh::sim
