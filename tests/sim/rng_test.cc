#include "sim/rng.h"

#include <gtest/gtest.h>

namespace rdh::sim {
namespace {

TEST(RngTest, SameSeedSameStreamOtherSeedDiverges) {
  Rng a(7), b(7), c(8);
  bool diverged = false;
  for (int i = 0; i < 100; ++i) {
    const uint64_t x = a.NextU64();
    EXPECT_EQ(x, b.NextU64());
    diverged |= x != c.NextU64();
  }
  EXPECT_TRUE(diverged);
}

TEST(RngTest, UniformStaysInItsRangeAndCoversIt) {
  Rng r(1);
  double lo = 1, hi = 0, sum = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double u = r.Uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    lo = std::min(lo, u);
    hi = std::max(hi, u);
    sum += u;
  }
  EXPECT_LT(lo, 1e-3);
  EXPECT_GT(hi, 1 - 1e-3);
  EXPECT_NEAR(sum / n, 0.5, 0.01);
  for (int i = 0; i < 1000; ++i) EXPECT_LT(r.Below(3), 3u);
}

TEST(RngTest, StateRestoresTheStream) {
  Rng r(3);
  r.NextU64();
  const Rng::State saved = r.state();
  const uint64_t next = r.NextU64();
  Rng other(99);
  other.set_state(saved);
  EXPECT_EQ(other.NextU64(), next);
}

}  // namespace
}  // namespace rdh::sim
