#include "nodes/evaluation.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>

#include "nodes/agent_factory.h"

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
  const RunConfig c = LoadRunConfig(RDH_SOURCE_DIR "/config/cn3.yaml",
                                    {"policy.references=all", "policy.cem.frame=nearest",
                                     "policy.cem.squash=disk"});
  auto policy = Fresh(c);
  const auto results = EvaluateRotations(c, *policy, 4);
  ASSERT_EQ(results.size(), 4u);
  EXPECT_EQ(results[0].condition.name, "world");
  EXPECT_EQ(results[3].condition.name, "rotated_body");
  for (const auto& r : results) {
    ASSERT_EQ(r.returns.size(), 4u);
    for (size_t k = 0; k < 4; ++k) {
      EXPECT_NEAR(r.returns[k], results[0].returns[k], 1e-3) << r.condition.name << " episode " << k;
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
    for (size_t k = 0; k < 4; ++k) largest = std::max(largest, std::abs(r.returns[k] - results[0].returns[k]));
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
  for (const char* name : {"\nworld\t2\t", "\nrotated\t2\t", "\nbody\t2\t", "\nrotated_body\t2\t"}) {
    EXPECT_NE(t.find(name), std::string::npos) << name;
  }
}

}  // namespace
}  // namespace rdh::nodes
