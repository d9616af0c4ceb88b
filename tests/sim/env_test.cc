#include "sim/env.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "sim/scripted_policy.h"

namespace rdh::sim {
namespace {

struct Preset {
  std::string name;
  EnvConfig config;
  int flat_obs_dim;
};
void PrintTo(const Preset& p, std::ostream* os) { *os << p.name; }

EnvConfig Make(const std::string& scenario, int agents, int obstacles = -1, int prey = -1) {
  EnvConfig c;
  c.scenario = scenario;
  c.params.num_agents = agents;
  c.params.num_obstacles = obstacles;
  c.params.num_prey = prey;
  return c;
}

// Mirrors config/*.yaml (tests/nodes checks that the files load to these).
std::vector<Preset> Presets() {
  return {{"cn3", Make("navigation", 3), 18},
          {"cn5", Make("navigation", 5), 30},
          {"cn7", Make("navigation", 7), 42},
          {"pp3", Make("predator_prey", 3), 20},
          {"pp6", Make("predator_prey", 6), 40},
          {"pp9", Make("predator_prey", 9), 60},
          {"cn3_obstacles", Make("navigation", 3, 2), 22},
          {"cn5_obstacles", Make("navigation", 5, 3), 36}};
}

// Runs one episode with scripted actions (deterministic given the world) and hashes every step.
uint64_t EpisodeHash(Env& env) {
  uint64_t h = 0;
  std::vector<Vec2> actions(env.num_agents());
  while (!env.done()) {
    for (int i = 0; i < env.num_agents(); ++i) {
      actions[i] = ScriptedAction(env.config().scenario, env.Observe(i));
    }
    env.Step(actions);
    h = h * 31 + env.world().Hash();
  }
  return h;
}

Vec2 Rotated(const Vec2& v, double a) {
  return Vec2(std::cos(a) * v.x() - std::sin(a) * v.y(), std::sin(a) * v.x() + std::cos(a) * v.y());
}

// An action in the unit disk: rotating it keeps every component in [-1, 1] (no clamping effect).
Vec2 DiskAction(Rng& rng) {
  const double r = std::sqrt(rng.Uniform()), a = 2 * std::numbers::pi * rng.Uniform();
  return Vec2(r * std::cos(a), r * std::sin(a));
}

class PresetTest : public ::testing::TestWithParam<Preset> {};

TEST_P(PresetTest, ShapesAreFiniteAndEpisodesLast25Steps) {
  const Preset& p = GetParam();
  Env env(p.config);
  EXPECT_EQ(env.flat_obs_dim(), p.flat_obs_dim);
  EXPECT_EQ(env.state_dim(), p.flat_obs_dim * env.num_agents());
  Rng rng(1);
  std::vector<float> flat(env.flat_obs_dim()), state(env.state_dim());
  std::vector<Vec2> actions(env.num_agents());
  for (int episode = 0; episode < 3; ++episode) {
    env.Reset();
    int steps = 0;
    while (!env.done()) {
      for (int i = 0; i < env.num_agents(); ++i) {
        const Observation obs = env.Observe(i);
        ASSERT_EQ(static_cast<int>(obs.others.size()), env.num_entities() - 1);
        for (const auto& e : obs.others) ASSERT_TRUE(e.pos.allFinite() && e.vel.allFinite());
        env.FlatObservation(i, flat);
        for (float v : flat) ASSERT_TRUE(std::isfinite(v));
        actions[i] = RandomAction(rng) * 1.5;  // out of range on purpose: clamped
      }
      env.State(state);
      for (float v : state) ASSERT_TRUE(std::isfinite(v));
      const StepResult r = env.Step(actions);
      ASSERT_TRUE(std::isfinite(r.reward));
      ASSERT_FALSE(r.terminal);
      ++steps;
      ASSERT_EQ(r.done, steps == 25);
    }
    EXPECT_EQ(steps, 25);
  }
  EXPECT_THROW(env.Step(actions), std::logic_error);
}

TEST_P(PresetTest, SameSeedSameTrajectoryOtherSeedDiverges) {
  EnvConfig c = GetParam().config;
  c.seed = 42;
  Env a(c), b(c);
  c.seed = 43;
  Env other(c);
  for (int episode = 0; episode < 3; ++episode) {
    const uint64_t ha = EpisodeHash(a);
    EXPECT_EQ(ha, EpisodeHash(b));
    EXPECT_NE(ha, EpisodeHash(other));
    a.Reset();
    b.Reset();
    other.Reset();
  }
}

INSTANTIATE_TEST_SUITE_P(AllPresets, PresetTest, ::testing::ValuesIn(Presets()),
                         [](const auto& info) { return info.param.name; });

// Pinned: a change in physics, scenario, RNG or the scripted policy shows up here. If the change
// is intended, update the value and say why in the commit.
TEST(EnvTest, GoldenTrajectoryHash) {
  EnvConfig c = Make("predator_prey", 3);
  c.seed = 2024;
  Env env(c);
  EXPECT_EQ(EpisodeHash(env), 11187775786567768299ULL);
}

TEST(EnvTest, FlatLayoutIsTheAuthors) {
  Env env(Make("predator_prey", 3));  // predators 0-2, prey 3, obstacles 4-5
  Rng rng(1);
  std::vector<Vec2> actions(3);
  for (int s = 0; s < 5; ++s) {
    for (auto& a : actions) a = RandomAction(rng);
    env.Step(actions);
  }
  std::vector<float> f(env.flat_obs_dim());
  env.FlatObservation(1, f);
  const World& w = env.world();
  auto expect = [&](int at, const Vec2& v) {
    EXPECT_FLOAT_EQ(f[at], static_cast<float>(v.x())) << at;
    EXPECT_FLOAT_EQ(f[at + 1], static_cast<float>(v.y())) << at;
  };
  const Vec2 me = w.state(1).pos;
  expect(0, w.state(1).vel);
  expect(2, me);
  expect(4, w.state(4).pos - me);  // obstacles first
  expect(6, w.state(5).pos - me);
  expect(8, w.state(0).pos - me);  // then other predators and the prey
  expect(10, w.state(2).pos - me);
  expect(12, w.state(3).pos - me);
  expect(14, w.state(0).vel);  // then their velocities
  expect(16, w.state(2).vel);
  expect(18, w.state(3).vel);
}

TEST(EnvTest, NavigationIsRotationAndTranslationEquivariant) {
  const double angle = 0.7345;  // not a multiple of 90 degrees
  const Vec2 shift(3.0, -1.5);
  Env a(Make("navigation", 4)), b(Make("navigation", 4));
  for (int i = 0; i < a.num_entities(); ++i) {
    b.mutable_world().state(i).pos = Rotated(a.world().state(i).pos, angle) + shift;
  }
  Rng rng(9);
  std::vector<Vec2> act_a(4), act_b(4);
  while (!a.done()) {
    for (int i = 0; i < 4; ++i) {
      act_a[i] = DiskAction(rng);
      act_b[i] = Rotated(act_a[i], angle);
    }
    const double ra = a.Step(act_a).reward, rb = b.Step(act_b).reward;
    EXPECT_NEAR(ra, rb, 1e-9);
    for (int i = 0; i < a.num_entities(); ++i) {
      EXPECT_NEAR((b.world().state(i).pos - Rotated(a.world().state(i).pos, angle) - shift).norm(),
                  0.0, 1e-9);
      EXPECT_NEAR((b.world().state(i).vel - Rotated(a.world().state(i).vel, angle)).norm(), 0.0,
                  1e-9);
    }
  }
}

TEST(EnvTest, BodyFrameGivesTheWorldTrajectoryWhenActionsAreConverted) {
  EnvConfig world_cfg = Make("navigation", 3);
  EnvConfig body_cfg = world_cfg;
  body_cfg.frame = ObservationFrame::kBody;
  Env w(world_cfg), b(body_cfg);
  for (int i = 0; i < b.num_entities(); ++i) b.mutable_world().state(i) = w.world().state(i);
  bool any_heading = false;
  for (double h : b.headings()) any_heading |= std::abs(h) > 1e-3;
  ASSERT_TRUE(any_heading);
  Rng rng(4);
  std::vector<Vec2> act_w(3), act_b(3);
  while (!w.done()) {
    for (int i = 0; i < 3; ++i) {
      act_w[i] = DiskAction(rng);
      act_b[i] = Rotated(act_w[i], -b.headings()[i]);
      const Observation ow = w.Observe(i), ob = b.Observe(i);
      EXPECT_NEAR((ob.own_vel - Rotated(ow.own_vel, -b.headings()[i])).norm(), 0.0, 1e-12);
      for (size_t j = 0; j < ow.others.size(); ++j) {
        EXPECT_NEAR((ob.others[j].pos - Rotated(ow.others[j].pos, -b.headings()[i])).norm(), 0.0,
                    1e-12);
        // The distance an agent sees does not depend on its heading.
        EXPECT_NEAR(ob.others[j].pos.norm(), ow.others[j].pos.norm(), 1e-12);
      }
    }
    EXPECT_NEAR(w.Step(act_w).reward, b.Step(act_b).reward, 1e-12);
    for (int i = 0; i < w.num_entities(); ++i) {
      EXPECT_NEAR((w.world().state(i).pos - b.world().state(i).pos).norm(), 0.0, 1e-12);
    }
  }
}

TEST(EnvTest, HeadingsAreRedrawnEachEpisodeInBodyFrame) {
  EnvConfig c = Make("predator_prey", 3);
  c.frame = ObservationFrame::kBody;
  Env env(c);
  const std::vector<double> first(env.headings().begin(), env.headings().end());
  env.Reset();
  EXPECT_NE(first[0], env.headings()[0]);
  for (double h : env.headings()) {
    EXPECT_GE(h, 0.0);
    EXPECT_LT(h, 2 * std::numbers::pi);
  }
}

TEST(EnvTest, RejectsBadActionsAndConfigs) {
  Env env(Make("navigation", 3));
  std::vector<Vec2> two(2, Vec2::Zero());
  EXPECT_THROW(env.Step(two), std::invalid_argument);
  std::vector<Vec2> nan(3, Vec2::Zero());
  nan[1].x() = std::nan("");
  try {
    env.Step(nan);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("action of agent 1 must be finite"), std::string::npos);
  }
  EnvConfig bad = Make("navigatoin", 3);
  try {
    Env e(bad);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown scenario 'navigatoin' (known: navigation, predator_prey)");
  }
  EnvConfig short_episode = Make("navigation", 3);
  short_episode.episode_limit = 0;
  EXPECT_THROW(Env e(short_episode), std::invalid_argument);
}

}  // namespace
}  // namespace rdh::sim
