#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "calib/linear_fit.hpp"
#include "common/errors.hpp"

using namespace tsesim::calib;

namespace {

// Sample mean, variance and covariance of replicated fits.
struct Moments2 {
  double ma = 0, mb = 0, vaa = 0, vbb = 0, vab = 0;
};

Moments2 moments(const std::vector<double>& a, const std::vector<double>& b) {
  Moments2 m;
  const double n = static_cast<double>(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) m.ma += a[i] / n, m.mb += b[i] / n;
  for (std::size_t i = 0; i < a.size(); ++i) {
    m.vaa += (a[i] - m.ma) * (a[i] - m.ma) / (n - 1);
    m.vbb += (b[i] - m.mb) * (b[i] - m.mb) / (n - 1);
    m.vab += (a[i] - m.ma) * (b[i] - m.mb) / (n - 1);
  }
  return m;
}

const std::vector<double> kX{0.0, 1.0, 2.0, 3.0, 4.0, 5.0};

}  // namespace

TEST(CalibLinearFit, ExactLineIsRecovered) {
  std::vector<double> y;
  for (double x : kX) y.push_back(3.0 - 2.0 * x);
  const auto f = fit_line(kX, y);
  EXPECT_NEAR(f.intercept, 3.0, 1e-13);
  EXPECT_NEAR(f.slope, -2.0, 1e-13);
  EXPECT_NEAR(f.r2, 1.0, 1e-14);
  EXPECT_NEAR(f.var_slope, 0.0, 1e-24);
  // Two points fix the line and say nothing of its scatter.
  const auto two = fit_line(std::vector<double>{1, 2}, std::vector<double>{1, -1});
  EXPECT_DOUBLE_EQ(two.slope, -2.0);
  EXPECT_TRUE(std::isnan(two.var_slope));
}

TEST(CalibLinearFit, UnweightedErrorsMatchTheAnalyticCovariance) {
  // y = 1 + 0.5 x + N(0, σ^2): var b = σ^2/Sxx, var a = σ^2 (1/n + x̄^2/Sxx), cov = -σ^2 x̄/Sxx. Over R replicates
  // the sample variances scatter by sqrt(2/R) = 2.2 % and the mean reported variance by sqrt(2/(n-2))/sqrt(R) =
  // 1.6 %: both checked at 4 of those. The covariance is checked at 4 of its own sampling error.
  const double sigma = 0.1, n = 6, mx = 2.5, sxx = 17.5;
  const int R = 4000;
  std::mt19937 rng(2024);
  std::normal_distribution<double> g(0.0, sigma);
  std::vector<double> a, b;
  double mean_var_b = 0, mean_var_a = 0, mean_cov = 0;
  for (int r = 0; r < R; ++r) {
    std::vector<double> y;
    for (double x : kX) y.push_back(1.0 + 0.5 * x + g(rng));
    const auto f = fit_line(kX, y);
    a.push_back(f.intercept), b.push_back(f.slope);
    mean_var_a += f.var_intercept / R, mean_var_b += f.var_slope / R, mean_cov += f.cov / R;
  }
  const double var_b = sigma * sigma / sxx, var_a = sigma * sigma * (1 / n + mx * mx / sxx);
  const double cov = -sigma * sigma * mx / sxx;
  const auto m = moments(a, b);
  EXPECT_NEAR(m.vbb, var_b, 4 * std::sqrt(2.0 / R) * var_b);
  EXPECT_NEAR(m.vaa, var_a, 4 * std::sqrt(2.0 / R) * var_a);
  EXPECT_NEAR(m.vab, cov, 4 * std::sqrt((var_a * var_b + cov * cov) / R));
  EXPECT_NEAR(mean_var_b, var_b, 4 * std::sqrt(2.0 / (n - 2) / R) * var_b);
  EXPECT_NEAR(mean_var_a, var_a, 4 * std::sqrt(2.0 / (n - 2) / R) * var_a);
  EXPECT_NEAR(mean_cov, cov, 4 * std::sqrt(2.0 / (n - 2) / R) * std::abs(cov));
  EXPECT_NEAR(m.ma, 1.0, 4 * std::sqrt(var_a / R));
  EXPECT_NEAR(m.mb, 0.5, 4 * std::sqrt(var_b / R));
}

TEST(CalibLinearFit, WeightedFitUsesTheStatedErrorsAndInflatesUnderstatedOnes) {
  // Errors σ_i growing with x. Exact data: the covariance is exactly (X^T W X)^-1.
  const std::vector<double> s{0.05, 0.05, 0.1, 0.1, 0.2, 0.4};
  double sw = 0, swx = 0, swxx = 0;
  for (std::size_t i = 0; i < kX.size(); ++i) {
    const double w = 1 / (s[i] * s[i]);
    sw += w, swx += w * kX[i], swxx += w * kX[i] * kX[i];
  }
  const double det = sw * swxx - swx * swx;
  std::vector<double> y;
  for (double x : kX) y.push_back(2.0 - x);
  const auto exact = fit_line(kX, y, s);
  EXPECT_NEAR(exact.slope, -1.0, 1e-13);
  EXPECT_NEAR(exact.var_slope, sw / det, 1e-12 * sw / det);
  EXPECT_NEAR(exact.var_intercept, swxx / det, 1e-12 * swxx / det);
  EXPECT_NEAR(exact.cov, -swx / det, 1e-12 * swx / det);

  // Noise three times the stated errors: the scale factor χ^2/dof has mean 9, so the mean reported variance is
  // 9 (X^T W X)^-1 (checked within 10 %, six of its sampling errors over R = 2000), and the real scatter agrees.
  const int R = 2000;
  std::mt19937 rng(7);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> b, dummy;
  double mean_var_b = 0;
  for (int r = 0; r < R; ++r) {
    std::vector<double> yr;
    for (std::size_t i = 0; i < kX.size(); ++i) yr.push_back(2.0 - kX[i] + 3 * s[i] * g(rng));
    const auto f = fit_line(kX, yr, s);
    b.push_back(f.slope), dummy.push_back(0.0);
    mean_var_b += f.var_slope / R;
  }
  EXPECT_NEAR(mean_var_b, 9 * sw / det, 0.1 * 9 * sw / det);
  EXPECT_NEAR(moments(b, dummy).vaa, 9 * sw / det, 4 * std::sqrt(2.0 / R) * 9 * sw / det);
}

TEST(CalibLinearFit, LineThroughTheOrigin) {
  // y = -40 x + noise: var b = σ^2/Σx^2 checked on the replicates' scatter.
  const std::vector<double> x{-0.1, -0.05, 0.05, 0.1, 0.15};
  const double sigma = 0.2, sxx = 0.0475;
  std::vector<double> y;
  for (double v : x) y.push_back(-40 * v);
  const auto exact = fit_through_origin(x, y);
  EXPECT_NEAR(exact.slope, -40, 1e-12);
  EXPECT_NEAR(exact.r2, 1.0, 1e-14);
  const int R = 4000;
  std::mt19937 rng(11);
  std::normal_distribution<double> g(0.0, sigma);
  std::vector<double> b, dummy;
  double mean_var = 0;
  for (int r = 0; r < R; ++r) {
    std::vector<double> yr;
    for (double v : x) yr.push_back(-40 * v + g(rng));
    const auto f = fit_through_origin(x, yr);
    b.push_back(f.slope), dummy.push_back(0);
    mean_var += f.var_slope / R;
  }
  const double var = sigma * sigma / sxx;
  EXPECT_NEAR(moments(b, dummy).vaa, var, 4 * std::sqrt(2.0 / R) * var);
  EXPECT_NEAR(mean_var, var, 4 * std::sqrt(2.0 / 4 / R) * var);  // dof = n - 1 = 4
}

TEST(CalibLinearFit, WeightedConstant) {
  const std::vector<double> y{2.0, 4.0}, s{1.0, 2.0};
  const auto c = fit_constant(y, s);
  EXPECT_DOUBLE_EQ(c.value, (2.0 + 4.0 / 4) / 1.25);
  // χ^2 = (0.4)^2 + (1.6/2)^2 = 0.8 < dof = 1: the stated errors stand, var = 1/Σw.
  EXPECT_DOUBLE_EQ(c.var_value, 1 / 1.25);
  const auto u = fit_constant(std::vector<double>{1, 2, 3, 4});
  EXPECT_DOUBLE_EQ(u.value, 2.5);
  EXPECT_DOUBLE_EQ(u.var_value, (5.0 / 3) / 4);
}

TEST(CalibLinearFit, RejectsBadInput) {
  const std::vector<double> x{1, 1, 1}, y{1, 2, 3};
  EXPECT_THROW(fit_line(x, y), tsesim::InputError);
  EXPECT_THROW(fit_line(std::vector<double>{1, 2}, y), tsesim::InputError);
  EXPECT_THROW(fit_line(kX, std::vector<double>(6, 1.0), std::vector<double>{1, 1, 1, 0, 1, 1}), tsesim::InputError);
  EXPECT_THROW(fit_through_origin(std::vector<double>{0, 0}, std::vector<double>{1, 2}), tsesim::InputError);
  EXPECT_THROW(fit_constant(std::vector<double>{}), tsesim::InputError);
}
