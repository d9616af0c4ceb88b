#include "nodes/run/evaluation.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>
#include <filesystem>

#include "nodes/run/agent_factory.h"
#include "nodes/run/checkpoint.h"

namespace rdh::nodes {
namespace {

std::shared_ptr<policy::AgentPolicy> Fresh(const RunConfig& c) {
  torch::manual_seed(11);
  const sim::Env env(c.env);
  auto p = MakePolicyFactory(c, MakePolicyLayout(env))();
  p->module().eval();
  return p;
}

TEST(RotationEvaluationTest, RdhNetWithAnEquivariantCemScoresTheSameInEveryCondition) {
  // All references, CEM in the nearest entity's frame and squashed into the disk (no box clamp):
  // the policy is exactly rotation-equivariant, so every condition plays the same episodes.
  const RunConfig c = LoadRunConfig(
      RDH_SOURCE_DIR "/config/cn3.yaml",
      {"policy.references=all", "policy.cem.frame=nearest", "policy.cem.squash=disk"});
  auto policy = Fresh(c);
  const auto results = EvaluateRotations(c, *policy, 4);
  ASSERT_EQ(results.size(), 4u);
  EXPECT_EQ(results[0].condition.name, "world");
  EXPECT_EQ(results[3].condition.name, "rotated_body");
  for (const auto& r : results) {
    ASSERT_EQ(r.returns.size(), 4u);
    for (size_t k = 0; k < 4; ++k) {
      EXPECT_NEAR(r.returns[k], results[0].returns[k], 1e-3)
          << r.condition.name << " episode " << k;
    }
  }
  // The episodes differ from each other (the test is not trivially met by a constant).
  EXPECT_GT(std::abs(results[0].returns[0] - results[0].returns[1]), 1e-3);
}

TEST(RotationEvaluationTest, AnMlpUtilityIsNotInvariant) {
  const RunConfig c = LoadRunConfig(RDH_SOURCE_DIR "/config/cn3_comix.yaml");
  auto policy = Fresh(c);
  const auto results = EvaluateRotations(c, *policy, 4);
  double largest = 0;
  for (const auto& r : results) {
    for (size_t k = 0; k < 4; ++k)
      largest = std::max(largest, std::abs(r.returns[k] - results[0].returns[k]));
  }
  EXPECT_GT(largest, 0.1);
}

TEST(RotationEvaluationTest, RotateWorldTurnsTheWholeInitialWorldRigidly) {
  sim::EnvConfig a = LoadRunConfig(RDH_SOURCE_DIR "/config/pp3.yaml").env, b = a;
  b.rotate_world = true;
  sim::Env plain(a), turned(b);
  for (int episode = 0; episode < 3; ++episode) {
    plain.Reset();
    turned.Reset();
    const auto p = plain.world().states(), q = turned.world().states();
    ASSERT_EQ(p.size(), q.size());
    bool moved = false;
    for (size_t i = 0; i < p.size(); ++i) {
      EXPECT_NEAR(p[i].pos.norm(), q[i].pos.norm(), 1e-9);  // about the origin
      moved |= (p[i].pos - q[i].pos).norm() > 1e-6;
      for (size_t j = 0; j < p.size(); ++j) {
        EXPECT_NEAR((p[i].pos - p[j].pos).norm(), (q[i].pos - q[j].pos).norm(), 1e-9);
      }
    }
    EXPECT_TRUE(moved);
  }
}

TEST(RotationEvaluationTest, TheTableNamesEveryConditionAndThePairedChange) {
  RunConfig c = LoadRunConfig(RDH_SOURCE_DIR "/config/cn3_comix.yaml");
  auto policy = Fresh(c);
  const auto results = EvaluateRotations(c, *policy, 2);
  const std::string t = RotationTable(results);
  EXPECT_EQ(t.substr(0, t.find('\n')), "condition\tepisodes\tmean\tstd\tchange");
  for (const char* name :
       {"\nworld\t2\t", "\nrotated\t2\t", "\nbody\t2\t", "\nrotated_body\t2\t"}) {
    EXPECT_NE(t.find(name), std::string::npos) << name;
  }
}

// A trained-looking model file: `c`'s network with weights from seed 5, written as model.rdhw.
std::filesystem::path ModelOf(const RunConfig& c, const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("rdh_transfer_test_" + name);
  std::filesystem::create_directories(dir);
  torch::manual_seed(5);
  auto p = MakePolicyFactory(c, MakePolicyLayout(sim::Env(c.env)))();
  WriteModel(dir / "model.rdhw", *p);
  return dir / "model.rdhw";
}

std::map<std::string, torch::Tensor> Params(policy::AgentPolicy& p) {
  std::map<std::string, torch::Tensor> out;
  for (const auto& t : p.module().named_parameters(true)) out.emplace(t.key(), t.value().clone());
  return out;
}

TEST(TransferTest, TheTargetTakesTheTasksSimSectionAndKeepsTheRunsPolicy) {
  const RunConfig run = LoadRunConfig(RDH_SOURCE_DIR "/config/cn3.yaml", {"seed=4"});
  const RunConfig t = TransferConfig(run, RDH_SOURCE_DIR "/config/cn5.yaml", {"sim.frame=body"});
  EXPECT_EQ(t.env.params.num_agents, 5);
  EXPECT_EQ(t.env.frame, sim::ObservationFrame::kBody);
  EXPECT_EQ(t.seed, 4u);
  EXPECT_EQ(t.policy.num_references, 3);  // the run's (cn5's own preset uses 1)
  EXPECT_EQ(TransferConfig(run, "", {"sim.num_agents=7"}).env.params.num_agents, 7);
}

// RDHNet's utility, RDHNet's actor (the encoder and its force head) and HPN's utility.
TEST(TransferTest, RdhNetAndHpnWeightsActInATeamOfAnotherSize) {
  for (const char* preset : {"cn3", "cn3_hpn", "pp3", "cn3_facmac_rdhnet", "pp3_maddpg_rdhnet"}) {
    const RunConfig run = LoadRunConfig(RDH_SOURCE_DIR "/config/" + std::string(preset) + ".yaml");
    const std::string bigger = std::string(preset).substr(0, 2) == "pp" ? "pp6" : "cn5";
    const RunConfig target = TransferConfig(run, RDH_SOURCE_DIR "/config/" + bigger + ".yaml", {});
    const auto model = ModelOf(run, preset);
    auto trained = LoadTransferPolicy(run, target, model, /*untrained=*/false);
    auto untrained = LoadTransferPolicy(run, target, model, /*untrained=*/true);
    // The trained weights arrived whole; the untrained network is another one.
    torch::manual_seed(5);
    auto source = MakePolicyFactory(run, MakePolicyLayout(sim::Env(run.env)))();
    const auto want = Params(*source), got = Params(*trained), fresh = Params(*untrained);
    ASSERT_EQ(want.size(), got.size()) << preset;
    bool differs = false;
    for (const auto& [name, value] : want) {
      EXPECT_TRUE(value.equal(got.at(name))) << preset << " " << name;
      differs |= !value.equal(fresh.at(name));
    }
    EXPECT_TRUE(differs) << preset;
    const ConditionResult r = EvaluateGreedy(target, *trained, 2, "transferred");
    EXPECT_EQ(r.returns.size(), 2u);
    EXPECT_TRUE(std::isfinite(r.mean)) << preset;
  }
}

// The message of the ConfigError of a transfer, "" if none.
std::string TransferError(const std::string& preset, const std::string& target) {
  const RunConfig run = LoadRunConfig(RDH_SOURCE_DIR "/config/" + preset + ".yaml");
  try {
    LoadTransferPolicy(run, TransferConfig(run, RDH_SOURCE_DIR "/config/" + target + ".yaml", {}),
                       ModelOf(run, preset), false);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(TransferTest, TheMlpAndTheActorsAndOtherEntityClassesAreRefusedWithTheReason) {
  EXPECT_EQ(TransferError("cn3_comix", "cn5"),
            "a mlp utility cannot act in another task: it reads the flat observation, whose size "
            "the team size sets; RDHNet and HPN weights are per entity class and transfer "
            "(policy.network rdhnet or hpn)");
  EXPECT_NE(TransferError("cn3_facmac", "cn5").find("a deterministic MLP actor cannot act"),
            std::string::npos);
  EXPECT_EQ(TransferError("cn3", "pp3"),
            "the target task's entity classes {agent, prey, obstacle} are not the run's {agent, "
            "landmark}: a class without a trained hypernetwork cannot act");
}

}  // namespace
}  // namespace rdh::nodes
