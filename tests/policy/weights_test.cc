#include "policy/weights.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "policy/mlp.h"
#include "policy/rdhnet.h"

namespace rdh::policy {
namespace {

RdhNet Net(uint64_t seed, std::vector<int> classes = {0, 0, 1, 1, 1}) {
  torch::manual_seed(seed);
  RdhNetConfig c;
  c.entity_classes = std::move(classes);
  return RdhNet(c);
}

bool SameWeights(torch::nn::Module& a, torch::nn::Module& b) {
  const auto pa = a.named_parameters(), pb = b.named_parameters();
  if (pa.size() != pb.size()) return false;
  for (const auto& p : pa) {
    if (!torch::equal(p.value(), pb[p.key()])) return false;
  }
  return true;
}

std::string LoadError(torch::nn::Module& net, const std::string& arch,
                      std::span<const uint8_t> blob) {
  try {
    LoadWeights(net, arch, blob);
  } catch (const WeightsError& e) {
    return e.what();
  }
  return "";
}

TEST(WeightsTest, RoundTripIsBitExact) {
  RdhNet a = Net(1), b = Net(2);
  ASSERT_FALSE(SameWeights(*a, *b));
  const auto blob = SaveWeights(*a, a->Architecture());
  EXPECT_EQ(BlobArchitecture(blob), a->Architecture());
  LoadWeights(*b, b->Architecture(), blob);
  EXPECT_TRUE(SameWeights(*a, *b));
  EXPECT_EQ(SaveWeights(*b, b->Architecture()), blob);
}

TEST(WeightsTest, AnotherArchitectureIsRejectedAndNothingChanges) {
  RdhNet a = Net(1), other = Net(3, {0, 0, 1, 2, 2});
  RdhNet before = Net(3, {0, 0, 1, 2, 2});
  const auto blob = SaveWeights(*a, a->Architecture());
  EXPECT_EQ(LoadError(*other, other->Architecture(), blob),
            "weights blob is for another architecture: blob '" + a->Architecture() +
                "', network '" + other->Architecture() + "'");
  EXPECT_TRUE(SameWeights(*other, *before));
  MlpUtility mlp(MlpUtilityConfig{.obs_dim = 18, .num_agents = 3});
  EXPECT_NE(LoadError(*mlp, mlp->Architecture(), blob).find("another architecture"),
            std::string::npos);
}

TEST(WeightsTest, TruncatedAndCorruptedBlobsAreRejectedAndNothingChanges) {
  RdhNet a = Net(1), b = Net(2), b_before = Net(2);
  auto blob = SaveWeights(*a, a->Architecture());
  const std::string arch = b->Architecture();
  EXPECT_EQ(LoadError(*b, arch, std::span(blob).first(5)),
            "weights blob truncated: 5 bytes is shorter than any blob");
  // Cut short anywhere, even after the last tensor (only the checksum lost): named as truncated.
  for (size_t keep : {blob.size() / 2, blob.size() - 3, size_t{40}}) {
    EXPECT_EQ(LoadError(*b, arch, std::span(blob).first(keep)),
              "weights blob truncated: " + std::to_string(keep) +
                  " bytes end before the tensors it declares (cut short?)")
        << keep;
  }
  auto flipped = blob;
  flipped[blob.size() / 2] ^= 0x40;
  EXPECT_NE(LoadError(*b, arch, flipped).find("weights blob corrupted: checksum mismatch"),
            std::string::npos);
  auto junk = blob;
  junk[0] = 'X';
  EXPECT_EQ(LoadError(*b, arch, junk), "not a weights blob: it does not start with \"RDHW\"");
  EXPECT_TRUE(SameWeights(*b, *b_before));
}

TEST(WeightsTest, NonFiniteWeightsAreRejected) {
  RdhNet a = Net(1), b = Net(2), b_before = Net(2);
  {
    torch::NoGradGuard g;
    a->named_parameters()["head2.bias"].fill_(NAN);
  }
  const auto blob = SaveWeights(*a, a->Architecture());
  EXPECT_EQ(LoadError(*b, b->Architecture(), blob),
            "weights blob tensor 'head2.bias' has non-finite values");
  EXPECT_TRUE(SameWeights(*b, *b_before));
}

}  // namespace
}  // namespace rdh::policy
