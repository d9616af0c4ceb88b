#include "nodes/run/policy_input.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "tests/policy/worlds.h"

namespace rdh::nodes {
namespace {

TEST(PolicyInputTest, LayoutsGiveOneClassPerKindPresent) {
  const PolicyLayout cn3 = MakePolicyLayout(sim::Env(rdh::testing::TaskConfig("navigation", 3, 0)));
  EXPECT_EQ(cn3.entity_classes, (std::vector<int>{0, 0, 1, 1, 1}));
  EXPECT_EQ(cn3.class_dims, (std::vector<int>{4, 2}));
  EXPECT_EQ(cn3.flat_dim, 18);
  const PolicyLayout pp3 =
      MakePolicyLayout(sim::Env(rdh::testing::TaskConfig("predator_prey", 3, 0)));
  EXPECT_EQ(pp3.entity_classes, (std::vector<int>{0, 0, 1, 2, 2}));
  EXPECT_EQ(pp3.class_dims, (std::vector<int>{4, 4, 2}));
  EXPECT_EQ(pp3.class_kinds[1], sim::EntityKind::kPrey);
  const PolicyLayout solo =
      MakePolicyLayout(sim::Env(rdh::testing::TaskConfig("navigation", 1, 0)));
  EXPECT_EQ(solo.entity_classes, (std::vector<int>{0}));  // no allies: landmarks are class 0
}

TEST(PolicyInputTest, BuilderRowsHoldTheAgentsObservations) {
  const sim::Env env = rdh::testing::RandomWorld("predator_prey", 6, 3);
  ObsBatchBuilder builder(MakePolicyLayout(env), 10);
  for (int i = 0; i < 6; ++i) builder.Set(9 - i, env, i);  // rows in reverse order
  const policy::ObsBatch b = builder.Batch(10);
  const policy::ObsBatch expected = rdh::testing::AllAgents(env);
  for (int i = 0; i < 6; ++i) {
    const int64_t row = 9 - i;
    EXPECT_TRUE(torch::equal(b.entity_pos[row], expected.entity_pos[i]));
    EXPECT_TRUE(torch::equal(b.entity_vel[row], expected.entity_vel[i]));
    EXPECT_TRUE(torch::equal(b.own_vel[row], expected.own_vel[i]));
    EXPECT_TRUE(torch::equal(b.flat[row], expected.flat[i]));
    EXPECT_EQ(b.agent_id[row].item<int64_t>(), i);
  }
  EXPECT_THROW(builder.Set(10, env, 0), std::out_of_range);
  // Fewer rows are the first rows, as views of the same storage.
  const policy::ObsBatch first = builder.Batch(4);
  EXPECT_EQ(first.entity_pos.size(0), 4);
  EXPECT_TRUE(torch::equal(first.entity_pos, b.entity_pos.narrow(0, 0, 4)));
  EXPECT_EQ(first.flat.data_ptr<float>(), b.flat.data_ptr<float>());
  EXPECT_THROW(builder.Batch(11), std::exception);
}

}  // namespace
}  // namespace rdh::nodes
