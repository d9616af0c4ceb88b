#include "nodes/analysis/latent.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "nodes/base/input_error.h"
#include "nodes/run/agent_factory.h"

namespace rdh::nodes {
namespace {

LatentResult Of(const std::string& preset, LatentOptions o = {.observations = 6, .angles = 12}) {
  const RunConfig c = LoadRunConfig(RDH_SOURCE_DIR "/config/" + preset + ".yaml");
  torch::manual_seed(2);
  auto p = MakePolicyFactory(c, MakePolicyLayout(sim::Env(c.env)))();
  p->module().eval();
  return LatentCompactness(c, *p, o);
}

TEST(LatentTest, RdhNetsRepresentationDoesNotMoveWhenTheWorldTurns) {
  for (const char* preset : {"cn3", "pp3"}) {
    const LatentResult r = Of(preset);
    EXPECT_EQ(r.pca.size(), 6u * 12u);
    EXPECT_GT(r.between, 1e-6) << preset << ": the observations themselves differ";
    EXPECT_LT(r.ratio, 1e-5) << preset;
  }
}

TEST(LatentTest, TheMlpAndHpnRepresentationsSpreadWithTheTurns) {
  for (const char* preset : {"cn3_comix", "cn3_hpn"}) {
    const LatentResult r = Of(preset);
    EXPECT_GT(r.ratio, 0.05) << preset;
  }
}

TEST(LatentTest, TheTableAndThePointsHaveOneLinePerRowAndPoint) {
  const LatentResult r = Of("cn3", {.observations = 3, .angles = 4});
  const std::string t = LatentTable(r);
  EXPECT_EQ(t.substr(0, t.find('\n')), "observations\tangles\tdims\twithin\tbetween\tratio");
  EXPECT_EQ(t.substr(t.find('\n') + 1, 8), "3\t4\t192\t");  // 3 references x 64
  const std::string p = LatentPoints(r);
  EXPECT_EQ(std::count(p.begin(), p.end(), '\n'), 1 + 3 * 4);
}

TEST(LatentTest, AnActorIsRefused) {
  const RunConfig c = LoadRunConfig(RDH_SOURCE_DIR "/config/cn3_iddpg.yaml");
  auto p = MakePolicyFactory(c, MakePolicyLayout(sim::Env(c.env)))();
  EXPECT_THROW(LatentCompactness(c, *p), ConfigError);
}

}  // namespace
}  // namespace rdh::nodes
