// The one mean and standard deviation: divisor n, as numpy's np.std and the authors' logs.
#include "nodes/base/stats.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace rdh::nodes {
namespace {

TEST(StatsTest, MeanAndPopulationStd) {
  const std::vector<double> v = {1.0, 2.0, 3.0, 4.0};
  const MeanStd s = MeanAndStd(v);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_DOUBLE_EQ(s.std, std::sqrt(1.25));  // np.std([1, 2, 3, 4])
}

TEST(StatsTest, OneValueHasNoSpreadAndNoneHasNoMean) {
  EXPECT_EQ(MeanAndStd(std::vector<double>{5.0}).std, 0.0);
  EXPECT_TRUE(std::isnan(MeanAndStd(std::vector<double>{}).mean));
}

TEST(StatsTest, NoCancellationFarFromZero) {
  // A one-pass sum of squares loses every digit here (1e18 - 1e18); two passes keep them.
  const std::vector<double> v = {1e9 + 1, 1e9 + 2, 1e9 + 3};
  EXPECT_NEAR(MeanAndStd(v).std, std::sqrt(2.0 / 3.0), 1e-6);
}

}  // namespace
}  // namespace rdh::nodes
