#include "policy/fused_kernels.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace rdh::policy::kernels {
namespace {

// Every float from -12 to 12 in steps of 2^-12 (both branches, their boundary at 0.625 and the
// clamp at 10), plus tiny values and 0: within 2 ulps of libm's tanh (relative 2.4e-7 of the
// value, where |tanh| > 2^-126).
TEST(FusedKernelsTest, TanhIsLibmsWithinTwoUlps) {
  std::vector<float> x;
  for (int i = -12 * 4096; i <= 12 * 4096; ++i) x.push_back(static_cast<float>(i) / 4096.0f);
  for (float v : {1e-30f, -1e-30f, 1e-7f, -3e-5f, 0.6249999f, 0.625f, 0.6250001f, 9.99f, 10.5f,
                  50.0f, -50.0f}) {
    x.push_back(v);
  }
  std::vector<float> y = x;
  TanhInPlace(y.data(), static_cast<int>(y.size()));
  double worst = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    const float want = std::tanh(x[i]);
    const double ulp = std::nextafter(std::fabs(want), 2.0f) - std::fabs(want);
    const double err = std::fabs(static_cast<double>(y[i]) - want) / ulp;
    worst = std::max(worst, err);
    ASSERT_LE(err, 2.0) << "tanh(" << x[i] << ") = " << y[i] << ", libm " << want;
  }
  RecordProperty("worst_ulps", std::to_string(worst));
  EXPECT_EQ(y[x.size() - 2], 1.0f);  // saturates exactly
  EXPECT_EQ(y[x.size() - 1], -1.0f);
}

}  // namespace
}  // namespace rdh::policy::kernels
