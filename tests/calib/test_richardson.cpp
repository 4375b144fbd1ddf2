// Extrapolation to zero spacing against series with a known limit and order.
#include <gtest/gtest.h>

#include <cmath>

#include "calib/richardson.hpp"

namespace tsesim::calib {
namespace {

std::vector<SpacingValue> series(double q0, double b, double p, std::vector<double> dxs, double err) {
  std::vector<SpacingValue> v;
  for (double dx : dxs) v.push_back({dx, q0 + b * std::pow(dx, p), err});
  return v;
}

TEST(Richardson, RecoversTheLimitAndTheOrderOfAnExactSeries) {
  for (double p : {1.0, 1.5, 2.0, 3.0}) {
    const auto e = extrapolate_to_zero_spacing(series(0.11, 0.05, p, {0.6, 0.4, 0.3, 0.2}, 1e-7));
    ASSERT_TRUE(e.has_value());
    EXPECT_TRUE(e->order_observed);
    EXPECT_NEAR(e->order, p, 0.01) << p;
    EXPECT_NEAR(e->limit, 0.11, 1e-5) << p;
    EXPECT_NEAR(e->slope, 0.05, 1e-3) << p;
    EXPECT_NEAR(e->finest_value, 0.11 + 0.05 * std::pow(0.2, p), 1e-12);
    EXPECT_NEAR(e->finest_relative_error(), 0.05 * std::pow(0.2, p) / 0.11, 1e-4);
  }
}

TEST(Richardson, TwoSpacingsUseTheAssumedOrder) {
  const auto e = extrapolate_to_zero_spacing(series(2.0, 3.0, 2.0, {0.4, 0.2}, 1e-3), 2.0);
  ASSERT_TRUE(e.has_value());
  EXPECT_FALSE(e->order_observed);
  EXPECT_NEAR(e->limit, 2.0, 1e-9);
  EXPECT_GT(e->limit_stderr, 1e-3);  // the extrapolation amplifies the errors of the two values
}

TEST(Richardson, NoisyDataWidenTheLimitsUncertainty) {
  // Values scattered by their errors: the limit stays within a few of its standard errors, which grow with the noise.
  auto pts = series(0.12, 0.04, 1.0, {0.6, 0.5, 0.4, 0.3}, 2e-3);
  const double kick[] = {1.0, -1.0, 0.8, -0.6};
  for (std::size_t k = 0; k < pts.size(); ++k) pts[k].value += kick[k] * 2e-3;
  const auto e = extrapolate_to_zero_spacing(pts);
  ASSERT_TRUE(e.has_value());
  EXPECT_LT(std::abs(e->limit - 0.12), 3.0 * e->limit_stderr);
  EXPECT_GT(e->limit_stderr, 2e-3);
  EXPECT_LT(e->order_low, e->order_high);
}

TEST(Richardson, RefusesTooFewOrRepeatedSpacings) {
  EXPECT_FALSE(extrapolate_to_zero_spacing({{0.4, 1.0, 0.1}}).has_value());
  EXPECT_FALSE(extrapolate_to_zero_spacing({{0.4, 1.0, 0.1}, {0.4, 1.1, 0.1}}).has_value());
  EXPECT_FALSE(extrapolate_to_zero_spacing({{0.4, 1.0, 0.0}, {0.2, 1.1, 0.1}}).has_value());
}

}  // namespace
}  // namespace tsesim::calib
