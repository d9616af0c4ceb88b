#include "nodes/run/run_config.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>

#include "nodes/run/config_keys.h"

namespace rdh::nodes {
namespace {

// The message of the ConfigError that parsing `yaml` raises ("" if it parses).
std::string ErrorOf(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  try {
    ParseRunConfig(yaml, "test.yaml", overrides);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(RunConfigTest, EveryPresetLoadsWithItsDimensions) {
  const std::map<std::string, int> expected = {
      {"cn3", 18}, {"cn5", 30}, {"cn7", 42},           {"pp3", 20},
      {"pp6", 40}, {"pp9", 60}, {"cn3_obstacles", 22}, {"cn5_obstacles", 36}};
  int found = 0;
  for (const auto& entry : std::filesystem::directory_iterator(RDH_SOURCE_DIR "/config")) {
    if (entry.path().extension() != ".yaml") continue;
    const std::string stem = entry.path().stem().string();
    const RunConfig c = LoadRunConfig(entry.path().string());
    const sim::Env env(c.env);
    if (expected.count(stem)) {
      EXPECT_EQ(env.flat_obs_dim(), expected.at(stem)) << stem;
      ++found;
    }
  }
  EXPECT_EQ(found, static_cast<int>(expected.size()));
}

TEST(RunConfigTest, MissingKeysKeepTheDefaults) {
  const RunConfig c = ParseRunConfig("sim:\n  scenario: predator_prey\n", "t.yaml");
  EXPECT_EQ(c.seed, 0u);
  EXPECT_EQ(c.env.params.num_agents, 3);
  EXPECT_EQ(c.env.params.num_prey, -1);
  EXPECT_EQ(c.env.episode_limit, 25);
  EXPECT_EQ(c.env.frame, sim::ObservationFrame::kWorld);
  EXPECT_DOUBLE_EQ(c.env.physics.damping, 0.25);
}

TEST(RunConfigTest, RuntimeSectionIsCheckedBeforeAnythingStarts) {
  const RunConfig c =
      ParseRunConfig("runtime:\n  namespace: exp_1/robots\n  step_timeout_ms: 250\n", "t.yaml");
  EXPECT_EQ(c.runtime.ns, "exp_1/robots");
  EXPECT_EQ(c.runtime.step_timeout_ms, 250);
  EXPECT_EQ(c.runtime.max_episode_lag, 1);
  EXPECT_NE(ErrorOf("runtime:\n  namespace: a-b\n").find("runtime.namespace"), std::string::npos);
  EXPECT_NE(ErrorOf("runtime:\n  namespace: a//b\n").find("runtime.namespace"), std::string::npos);
  EXPECT_NE(ErrorOf("runtime:\n  step_timeout_ms: 0\n").find("runtime.step_timeout_ms"),
            std::string::npos);
  EXPECT_NE(ErrorOf("runtime:\n  weights_every: 3\n").find("unknown key 'runtime.weights_every'"),
            std::string::npos);
}

TEST(RunConfigTest, UnknownKeysAreErrorsListingTheValidOnes) {
  EXPECT_EQ(ErrorOf("sim:\n  num_agent: 3\n"),
            "test.yaml: unknown key 'sim.num_agent' (valid keys of sim: scenario, num_agents, "
            "num_obstacles, reward, episode_limit, frame, rotate_world, physics)");
  EXPECT_EQ(ErrorOf("simm: {}\n"),
            "test.yaml: unknown key 'simm' (valid keys: seed, sim, policy, learner, runtime)");
  // num_prey is a predator_prey parameter, not a navigation one.
  EXPECT_NE(
      ErrorOf("sim:\n  scenario: navigation\n  num_prey: 2\n").find("unknown key 'sim.num_prey'"),
      std::string::npos);
  EXPECT_NE(ErrorOf("sim:\n  physics:\n    dtt: 0.1\n").find("unknown key 'sim.physics.dtt'"),
            std::string::npos);
}

TEST(RunConfigTest, WrongTypesNameTheFileKeyAndValue) {
  EXPECT_EQ(ErrorOf("sim:\n  num_agents: three\n"),
            "test.yaml: sim.num_agents must be an integer, got 'three'");
  EXPECT_EQ(ErrorOf("sim:\n  num_agents: 2.5\n"),
            "test.yaml: sim.num_agents must be an integer, got '2.5'");
  EXPECT_EQ(ErrorOf("sim:\n  physics:\n    dt: fast\n"),
            "test.yaml: sim.physics.dt must be a finite number, got 'fast'");
  EXPECT_EQ(ErrorOf("sim:\n  num_agents: [1, 2]\n"),
            "test.yaml: sim.num_agents must be an integer, got a list");
  EXPECT_EQ(ErrorOf("sim: 3\n"), "test.yaml: sim must be a mapping of keys to values, got '3'");
}

TEST(RunConfigTest, OutOfRangeValuesNameTheRule) {
  EXPECT_EQ(ErrorOf("sim:\n  num_agents: 0\n"),
            "test.yaml: sim.num_agents must be in [1, 64], got '0'");
  EXPECT_EQ(ErrorOf("sim:\n  physics:\n    damping: 1.5\n"),
            "test.yaml: sim.physics.damping must be in [0, 1), got '1.5'");
  EXPECT_EQ(ErrorOf("seed: -1\n"), "test.yaml: seed must be in [0, 9223372036854775807], got '-1'");
  EXPECT_EQ(ErrorOf("sim:\n  scenario: predator_prey\n  num_prey: 0\n"),
            "test.yaml: sim.num_prey must be >= 1 (or -1: the paper's table), got 0");
  EXPECT_EQ(ErrorOf("policy:\n  static_velocity: relative\n  static_velocity_scale: 0\n"),
            "test.yaml: policy.static_velocity_scale must be > 0, got 0");
  EXPECT_EQ(ErrorOf("policy:\n  static_velocity_scale: 0.25\n"),
            "test.yaml: policy.static_velocity_scale applies to static_velocity relative or "
            "direction; must be 1 with zero, got 0.25");
  EXPECT_EQ(ErrorOf("policy:\n  static_velocity: direction\n  static_velocity_scale: 0.25\n"), "");
}

TEST(RunConfigTest, EnumsListTheirChoices) {
  EXPECT_EQ(ErrorOf("sim:\n  scenario: spread\n"),
            "test.yaml: sim.scenario must be one of {navigation, predator_prey}, got 'spread'");
  EXPECT_EQ(ErrorOf("sim:\n  frame: north\n"),
            "test.yaml: sim.frame must be one of {world, body}, got 'north'");
  EXPECT_EQ(ErrorOf("sim:\n  reward: mine\n"),
            "test.yaml: sim.reward must be one of {authors, pairs}, got 'mine'");
  EXPECT_EQ(ErrorOf("policy:\n  static_velocity: own\n"),
            "test.yaml: policy.static_velocity must be one of {zero, relative, direction}, got "
            "'own'");
}

TEST(RunConfigTest, BrokenYamlAndMissingFilesAreReported) {
  EXPECT_NE(ErrorOf("sim: [\n").find("test.yaml: not valid YAML (line"), std::string::npos);
  try {
    LoadRunConfig("/nonexistent/x.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "configuration file /nonexistent/x.yaml: no such file");
  }
}

// The message of the ConfigError that loading `path` raises ("" if it loads).
std::string LoadErrorOf(const std::string& path) {
  try {
    LoadRunConfig(path);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(RunConfigTest, ADirectoryOrASpecialFileIsNotAConfiguration) {
  EXPECT_EQ(LoadErrorOf(RDH_SOURCE_DIR "/config"),
            "configuration file " RDH_SOURCE_DIR "/config: is a directory, not a file");
  EXPECT_EQ(LoadErrorOf("/dev/null"), "configuration file /dev/null: is not a regular file");
}

TEST(RunConfigTest, AnEmptyConfigurationIsAnErrorUnlessItSaysDefaults) {
  const std::string expected =
      "test.yaml: the configuration is empty; give a preset (config/*.yaml), or write {} to train "
      "on every default";
  EXPECT_EQ(ErrorOf(""), expected);
  EXPECT_EQ(ErrorOf("# only a comment\n\n"), expected);
  EXPECT_EQ(ErrorOf("", {"sim.num_agents=5"}), expected);
  EXPECT_EQ(ErrorOf("{}"), "");
}

TEST(RunConfigTest, ADuplicateKeyAtAnyDepthNamesTheKeyAndBothLines) {
  EXPECT_EQ(ErrorOf("sim:\n  num_agents: 3\n  num_agents: 5\n"),
            "test.yaml: key sim.num_agents appears twice (lines 2 and 3); keep one");
  EXPECT_EQ(ErrorOf("seed: 1\nsim:\n  scenario: navigation\nseed: 2\n"),
            "test.yaml: key seed appears twice (lines 1 and 4); keep one");
  EXPECT_EQ(ErrorOf("policy:\n  cem:\n    samples: 64\n    elites: 6\n    samples: 32\n"),
            "test.yaml: key policy.cem.samples appears twice (lines 3 and 5); keep one");
  // A section given twice is a duplicate too, even when its keys differ.
  EXPECT_EQ(ErrorOf("sim:\n  num_agents: 3\nlearner:\n  lr: 0.01\nsim:\n  frame: body\n"),
            "test.yaml: key sim appears twice (lines 1 and 5); keep one");
  // The same key in two different sections, or in flow style, is fine / caught alike.
  EXPECT_EQ(ErrorOf("sim:\n  episode_limit: 25\nlearner:\n  t_max: 25\n"), "");
  EXPECT_EQ(ErrorOf("sim: {num_agents: 3, num_agents: 4}\n"),
            "test.yaml: key sim.num_agents appears twice (lines 1 and 1); keep one");
}

TEST(RunConfigTest, OverridesApplyOnTopOfTheFile) {
  const RunConfig c = ParseRunConfig("sim:\n  num_agents: 3\n", "t.yaml",
                                     {"sim.num_agents=5", "seed=9", "sim.physics.dt=0.05"});
  EXPECT_EQ(c.env.params.num_agents, 5);
  EXPECT_EQ(c.seed, 9u);
  EXPECT_EQ(c.env.seed, 9u);
  EXPECT_DOUBLE_EQ(c.env.physics.dt, 0.05);
  EXPECT_EQ(ErrorOf("{}", {"sim.num_agents"}),
            "--set sim.num_agents: expected key=value (for example sim.num_agents=5)");
  EXPECT_EQ(ErrorOf("{}", {"sim.bogus=1"}),
            "test.yaml: unknown key 'sim.bogus' (valid keys of sim: scenario, num_agents, "
            "num_obstacles, reward, episode_limit, frame, rotate_world, physics)");
  EXPECT_EQ(ErrorOf("sim:\n  num_agents: 3\n", {"sim.num_agents.x=1"}),
            "--set sim.num_agents.x=1: 'num_agents' is not a section");
}

TEST(RunConfigTest, ResolvedYamlParsesBackToTheSameConfig) {
  const RunConfig a = LoadRunConfig(RDH_SOURCE_DIR "/config/pp6.yaml", {"sim.frame=body"});
  const RunConfig b = ParseRunConfig(ToYaml(a), "resolved.yaml");
  EXPECT_EQ(ToYaml(a), ToYaml(b));
  EXPECT_EQ(b.env.params.num_agents, 6);
  EXPECT_EQ(b.env.params.num_prey, 2);
  EXPECT_EQ(b.env.frame, sim::ObservationFrame::kBody);
}

}  // namespace
}  // namespace rdh::nodes

namespace rdh::nodes {
namespace {

TEST(RunConfigTest, LearnerMistakesAreCaughtBeforeAnythingRuns) {
  EXPECT_EQ(ErrorOf("learner:\n  algorithm: ppo\n"),
            "test.yaml: learner.algorithm must be one of {comix, covdn, facmac, maddpg, iddpg}, "
            "got 'ppo'");
  EXPECT_EQ(ErrorOf("learner:\n  batch_size: 64\n  buffer_size: 32\n"),
            "test.yaml: learner.batch_size must be <= learner.buffer_size (32), got 64");
  EXPECT_EQ(ErrorOf("learner:\n  lr: -0.01\n"),
            "test.yaml: learner.lr must be in [1e-12, 10], got '-0.01'");
  EXPECT_NE(ErrorOf("learner:\n  learning_rate: 0.1\n").find("unknown key 'learner.learning_rate'"),
            std::string::npos);
  EXPECT_EQ(ErrorOf("policy:\n  network: transformer\n"),
            "test.yaml: policy.network must be one of {rdhnet, mlp, hpn}, got 'transformer'");
  EXPECT_EQ(ErrorOf("policy:\n  cem:\n    samples: 4\n    elites: 6\n"),
            "test.yaml: policy.cem.elites must be <= policy.cem.samples (4), got 6");
  EXPECT_EQ(ErrorOf("learner:\n  gamma: 1.5\n"),
            "test.yaml: learner.gamma must be in [0, 1], got '1.5'");
  EXPECT_EQ(ErrorOf("policy:\n  network: hpn\nlearner:\n  algorithm: facmac\n"),
            "test.yaml: policy.network must be mlp or rdhnet for learner.algorithm facmac (its "
            "actor: an MLP, or RDHNet's equivariant one; docs/configuration.md), got hpn");
  EXPECT_EQ(ErrorOf("policy:\n  network: mlp\nlearner:\n  algorithm: iddpg\n  critic_lr: 0\n"),
            "test.yaml: learner.critic_lr must be in [1e-12, 10], got '0'");
  // RDHNet as the critic: FACMAC's and IDDPG's per-agent critic only.
  EXPECT_EQ(
      ErrorOf("learner:\n  algorithm: maddpg\n  critic: rdhnet\n"),
      "test.yaml: learner.critic rdhnet needs a per-agent critic, learner.algorithm facmac or "
      "iddpg (MADDPG's critic is one MLP on the state and every action; COMIX's utility is "
      "policy.network), got maddpg");
  EXPECT_NE(ErrorOf("learner:\n  critic: rdhnet\n"), "");  // COMIX (the default)
  EXPECT_EQ(ErrorOf("learner:\n  algorithm: iddpg\n  critic: hpn\n"),
            "test.yaml: learner.critic must be one of {mlp, rdhnet}, got 'hpn'");
  EXPECT_EQ(ErrorOf("learner:\n  algorithm: iddpg\n  critic: rdhnet\n"), "");
  // The MLP actor's squash is a key of the MLP network only (RDHNet's actor is always the disk).
  EXPECT_EQ(
      ErrorOf("policy:\n  network: mlp\n  actor_squash: disk\nlearner:\n  algorithm: maddpg\n"),
      "");
  EXPECT_NE(ErrorOf("policy:\n  network: rdhnet\n  actor_squash: disk\n")
                .find("unknown key 'policy.actor_squash'"),
            std::string::npos);
  EXPECT_EQ(ErrorOf("policy:\n  network: mlp\n  actor_squash: round\n"),
            "test.yaml: policy.actor_squash must be one of {box, disk}, got 'round'");
  EXPECT_EQ(ErrorOf("policy:\n  network: mlp\nlearner:\n  algorithm: facmac\n  critic: rdhnet\n"),
            "");
}

TEST(RunConfigTest, AlgorithmChoosesTheMixer) {
  EXPECT_EQ(ParseRunConfig("learner:\n  algorithm: covdn\n", "t").learner.comix.mixer,
            learner::MixerKind::kVdn);
  EXPECT_EQ(ParseRunConfig("{}", "t").learner.comix.mixer, learner::MixerKind::kQmix);
  const RunConfig m = ParseRunConfig(
      "policy:\n  network: mlp\nlearner:\n  algorithm: maddpg\n  lr: 0.005\n  critic_lr: 0.02\n",
      "t");
  EXPECT_TRUE(m.learner.actor_critic_algorithm());
  EXPECT_EQ(m.learner.actor_critic.kind, learner::ActorCriticKind::kMaddpg);
  EXPECT_DOUBLE_EQ(m.learner.actor_critic.actor_lr, 0.005);
  EXPECT_DOUBLE_EQ(m.learner.actor_critic.critic_lr, 0.02);
  EXPECT_FALSE(ParseRunConfig("{}", "t").learner.actor_critic_algorithm());
}

}  // namespace
}  // namespace rdh::nodes

namespace rdh::nodes {
namespace {

// Every scalar of a YAML document by its dotted key.
std::map<std::string, std::string> Flatten(const YAML::Node& n, const std::string& prefix = "") {
  std::map<std::string, std::string> out;
  if (n.IsMap()) {
    for (const auto& kv : n) {
      const std::string key = kv.first.as<std::string>();
      for (auto& [k, v] : Flatten(kv.second, prefix.empty() ? key : prefix + "." + key)) out[k] = v;
    }
  } else if (n.IsScalar()) {
    out[prefix] = n.Scalar();
  } else if (n.IsNull()) {
    out[prefix] = "";
  }
  return out;
}

// The configurations of the recorded runs (written by ToYaml at the time) load, and mean what
// they meant: every key they hold reads back to the same value, and every key added since holds
// its default.
TEST(RunConfigTest, EveryRecordedConfigLoadsAndMeansTheSame) {
  int files = 0;
  for (const auto& entry :
       std::filesystem::recursive_directory_iterator(RDH_SOURCE_DIR "/bench/results")) {
    if (entry.path().filename() != "config.yaml") continue;
    ++files;
    const std::string path = entry.path().string();
    const RunConfig c = LoadRunConfig(path);
    const auto recorded = Flatten(YAML::LoadFile(path));
    const auto now = Flatten(YAML::Load(ToYaml(c)));
    // The defaults of a run of the same scenario, network and algorithm (the keys that apply
    // depend on them).
    const auto defaults = Flatten(YAML::Load(ToYaml(ParseRunConfig(
        "sim:\n  scenario: " + c.env.scenario +
            "\npolicy:\n  network: " + std::string(NetworkKindName(c.policy.network)) +
            "\nlearner:\n  algorithm: " + AlgorithmName(c.learner.algorithm) + "\n",
        "d"))));
    for (const auto& [key, value] : recorded) {
      ASSERT_TRUE(now.count(key)) << path << ": " << key << " is no longer written";
      EXPECT_EQ(now.at(key), value) << path << ": " << key;
    }
    for (const auto& [key, value] : now) {
      if (!recorded.count(key)) EXPECT_EQ(value, defaults.at(key)) << path << ": new key " << key;
    }
  }
  EXPECT_GE(files, 200);  // the recorded runs are there to be checked
}

// docs/configuration.md's key table is the one the key declarations give (nodes/run/
// config_keys.cc): every key, its default, its values. On a change, paste the table printed here.
TEST(RunConfigTest, TheDocumentedKeyTableIsTheDeclaredOne) {
  std::ifstream in(RDH_SOURCE_DIR "/docs/configuration.md");
  ASSERT_TRUE(in) << "docs/configuration.md";
  const std::string doc((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string table = ConfigReference();
  EXPECT_NE(doc.find(table), std::string::npos)
      << "docs/configuration.md does not hold the key table; it should read:\n"
      << table;
  for (const ConfigKey& k : ConfigKeys())
    EXPECT_NE(table.find("| `" + k.FullName() + "` |"), std::string::npos) << k.FullName();
}

}  // namespace
}  // namespace rdh::nodes
