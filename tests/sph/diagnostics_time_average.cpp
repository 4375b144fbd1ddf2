#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "common/errors.hpp"
#include "sph/diagnostics/time_average.hpp"

using namespace tsesim::diag;

namespace {

constexpr double kPi = std::numbers::pi;

struct Series {
  std::vector<double> t, y;
};

// mean + start-up transient a e^{-t/τ} + a periodic ripple of period T + white noise.
Series synthetic(double mean, double a, double tau, double ripple, double T, double noise, int per_period, int periods,
                 unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, noise);
  Series s;
  const double dt = T / per_period;
  for (int i = 0; i < per_period * periods; ++i) {
    const double t = i * dt;
    s.t.push_back(t);
    s.y.push_back(mean + a * std::exp(-t / tau) + ripple * std::sin(2 * kPi * t / T + 0.3) + (noise > 0 ? g(rng) : 0));
  }
  return s;
}

}  // namespace

TEST(DiagnosticsTimeAverage, WholePeriodsCancelARippleExactly) {
  // Uniform samples over whole periods: the sine sums to zero, so the mean is exact and the spread is zero.
  const double T = 0.1;
  const auto s = synthetic(2.0, 0.0, 1.0, 0.5, T, 0.0, 40, 6, 1);
  const auto a = average_whole_periods(s.t, s.y, 0.0, T);
  EXPECT_EQ(a.periods, 5u);  // the sixth period is incomplete: the series ends one sample before it closes
  EXPECT_NEAR(a.mean, 2.0, 1e-12);
  EXPECT_NEAR(a.stderr_mean, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(a.t_end, 0.5);
  // A window that starts mid-period, on a sample, still uses whole periods only.
  const auto b = average_whole_periods(s.t, s.y, s.t[15], T);
  EXPECT_EQ(b.periods, 5u);
  EXPECT_NEAR(b.mean, 2.0, 1e-12);
}

TEST(DiagnosticsTimeAverage, ASeriesShorterThanOnePeriodHasNoMean) {
  // Not a zero with no error, which a fit would take as an exact measurement: no value at all.
  const double T = 0.1;
  const auto s = synthetic(2.0, 0.0, 1.0, 0.5, T, 0.0, 40, 1, 1);  // one sample short of a whole period
  const auto a = average_whole_periods(s.t, s.y, 0.0, T);
  EXPECT_EQ(a.periods, 0u);
  EXPECT_TRUE(std::isnan(a.mean));
  EXPECT_TRUE(std::isinf(a.stderr_mean));
}

TEST(DiagnosticsTimeAverage, StandardErrorOfWhiteNoiseMatchesTheory) {
  // With white noise σ and m samples per period the period means scatter by σ/sqrt(m); the reported stderr over K
  // periods estimates σ/sqrt(mK) with a relative spread of 1/sqrt(2(K-1)) = 5 % for K = 200.
  const double T = 0.1, sigma = 0.3;
  const int m = 25, K = 200;
  const auto s = synthetic(1.0, 0.0, 1.0, 0.0, T, sigma, m, K + 1, 7);
  const auto a = average_whole_periods(s.t, s.y, 0.0, T);
  ASSERT_EQ(a.periods, static_cast<std::size_t>(K));
  const double expected = sigma / std::sqrt(double(m) * K);
  EXPECT_NEAR(a.stderr_mean, expected, 4 * expected / std::sqrt(2.0 * (K - 1)));
  EXPECT_NEAR(a.mean, 1.0, 4 * expected);
}

TEST(DiagnosticsTimeAverage, StartupEndsWhenTheTransientSinksIntoTheNoise) {
  // A transient of 50 σ decaying with τ = T/4: it is below σ/2 after τ ln 100 ≈ 1.15 T. MSER must cut at least the
  // part where it exceeds 3 σ (t < τ ln(50/3) = 0.70 T) and no more than a few periods.
  const double T = 0.1, sigma = 0.01;
  const auto s = synthetic(1.0, 50 * sigma, T / 4, 0.2 * sigma, T, sigma, 50, 30, 3);
  const auto st = detect_startup(s.t, s.y);
  EXPECT_TRUE(st.settled);
  EXPECT_GT(st.time, 0.70 * T);
  EXPECT_LT(st.time, 4 * T);
  const auto r = analyse_series(s.t, s.y, T, Tolerance{1e-3, 0.0, 3});
  EXPECT_NEAR(r.average.mean, 1.0, 4 * r.average.stderr_mean);
  EXPECT_TRUE(r.converged);
}

TEST(DiagnosticsTimeAverage, ADriftingSeriesIsNotSettled) {
  // A ramp never settles: MSER's minimum runs to the edge of the searched half.
  std::vector<double> t, y;
  for (int i = 0; i < 500; ++i) {
    t.push_back(i * 1e-3);
    y.push_back(i * 1e-3);
  }
  const auto st = detect_startup(t, y);
  EXPECT_FALSE(st.settled);
  EXPECT_FALSE(analyse_series(t, y, 0.05, Tolerance{0.5, 0.0, 2}).converged);
}

TEST(DiagnosticsTimeAverage, ConvergenceUsesRelativeOrAbsoluteTolerance) {
  PeriodAverage a;
  a.mean = 2.0;
  a.stderr_mean = 0.01;
  a.periods = 4;
  EXPECT_TRUE(converged(a, {0.01, 0.0, 3}));
  EXPECT_FALSE(converged(a, {0.001, 0.0, 3}));
  EXPECT_FALSE(converged(a, {0.01, 0.0, 5}));
  a.mean = 0.0;  // a neutral element at f_z = 0: only the absolute tolerance can be met
  EXPECT_FALSE(converged(a, {0.5, 0.0, 3}));
  EXPECT_TRUE(converged(a, {0.5, 0.02, 3}));
}

TEST(DiagnosticsTimeAverage, RejectsBadSeries) {
  const std::vector<double> t{0.0, 0.1, 0.1}, y{1, 2, 3};
  EXPECT_THROW(detect_startup(t, y), tsesim::InputError);
  const std::vector<double> t2{0.0, 0.1}, y2{1};
  EXPECT_THROW(average_whole_periods(t2, y2, 0.0, 0.1), tsesim::InputError);
  // Sampled more coarsely than the period: a period with no sample is an error, not a silent gap.
  const std::vector<double> t3{0.0, 1.0, 2.0}, y3{1, 1, 1};
  EXPECT_THROW(average_whole_periods(t3, y3, 0.0, 0.4), tsesim::InputError);
}
