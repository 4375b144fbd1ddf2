#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "common/errors.hpp"
#include "sph/diagnostics/exponential_fit.hpp"

using namespace tsesim::diag;

namespace {

// ln S continuous and piecewise linear: slope -k[s] between the breaks, ln S(0) = ln S0.
std::vector<double> decay(const std::vector<double>& N, double S0, const std::vector<double>& k,
                          const std::vector<double>& breaks, double noise = 0.0, unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, noise);
  std::vector<double> S;
  for (double n : N) {
    double ln = std::log(S0), from = 0.0;
    for (std::size_t s = 0; s < k.size(); ++s) {
      const double to = s < breaks.size() ? std::min(n, breaks[s]) : n;
      if (to > from) ln -= k[s] * (to - from);
      if (s < breaks.size()) from = breaks[s];
      if (n <= from) break;
    }
    S.push_back(std::exp(ln + (noise > 0 ? g(rng) : 0.0)));
  }
  return S;
}

std::vector<double> grid(double step, int count) {
  std::vector<double> N;
  for (int i = 0; i < count; ++i) N.push_back(i * step);
  return N;
}

}  // namespace

TEST(DiagnosticsExponentialFit, SingleExponentialNeedsNoBreak) {
  const auto N = grid(0.1, 51);
  const auto S = decay(N, 0.9, {0.8}, {});
  const auto f = fit_segregation_decay(N, S);
  ASSERT_EQ(f.segments.size(), 1u);
  EXPECT_NEAR(f.k3(), 0.8, 1e-10);
  EXPECT_NEAR(f.segments[0].S0, 0.9, 1e-10);
  EXPECT_NEAR(f.segments[0].r2, 1.0, 1e-12);
  EXPECT_TRUE(std::isnan(f.k1()));
}

TEST(DiagnosticsExponentialFit, ExactExponentialWithOneBreakRecoversBothRatesAndTheBreak) {
  // Break at N = 1.73, between samples 0.05 apart.
  const auto N = grid(0.05, 121);
  const auto S = decay(N, 1.0, {1.9, 0.35}, {1.73});
  const auto f = fit_segregation_decay(N, S);
  ASSERT_EQ(f.segments.size(), 2u);
  EXPECT_NEAR(f.k1(), 1.9, 1e-9);
  EXPECT_NEAR(f.k3(), 0.35, 1e-9);
  ASSERT_EQ(f.breaks_N.size(), 1u);
  EXPECT_NEAR(f.breaks_N[0], 1.73, 1e-8);
  EXPECT_NEAR(f.segments[0].S0, 1.0, 1e-9);
}

TEST(DiagnosticsExponentialFit, TwoBreaksGiveK1K2K3) {
  const auto N = grid(0.05, 141);
  const auto S = decay(N, 0.95, {2.4, 1.1, 0.2}, {1.12, 3.07});
  const auto f = fit_segregation_decay(N, S);
  ASSERT_EQ(f.segments.size(), 3u);
  EXPECT_NEAR(f.k1(), 2.4, 1e-9);
  EXPECT_NEAR(f.k2(), 1.1, 1e-9);
  EXPECT_NEAR(f.k3(), 0.2, 1e-9);
  EXPECT_NEAR(f.breaks_N[0], 1.12, 1e-8);
  EXPECT_NEAR(f.breaks_N[1], 3.07, 1e-8);
  // Forcing a single break still gives the long-term rate of the last stretch within its segment.
  const auto one = fit_segregation_decay_fixed(N, S, 1);
  EXPECT_EQ(one.segments.size(), 2u);
  EXPECT_GT(one.sse, f.sse);
}

TEST(DiagnosticsExponentialFit, NoisyDecayRecoversRatesWithinTheirErrors) {
  // 2 % noise on S. Rates must come back within 4 of their own standard errors, and the breaks within 0.25 rev.
  const auto N = grid(0.025, 241);
  const auto S = decay(N, 1.0, {2.0, 0.9, 0.25}, {1.0, 3.0}, 0.02, 99);
  const auto f = fit_segregation_decay(N, S);
  ASSERT_EQ(f.segments.size(), 3u);
  const double truth[] = {2.0, 0.9, 0.25};
  for (std::size_t s = 0; s < 3; ++s) {
    EXPECT_GT(f.segments[s].k_stderr, 0.0);
    EXPECT_NEAR(f.segments[s].k, truth[s], 4 * f.segments[s].k_stderr) << "segment " << s;
  }
  EXPECT_NEAR(f.breaks_N[0], 1.0, 0.25);
  EXPECT_NEAR(f.breaks_N[1], 3.0, 0.25);
}

TEST(DiagnosticsExponentialFit, PointsAtOrBelowTheFloorAreLeftOut) {
  const auto N = grid(0.1, 40);
  auto S = decay(N, 1.0, {0.5}, {});
  S[5] = 0.0;
  DecayFitOptions opt;
  opt.min_S = 0.1;  // exp(-0.5 N) < 0.1 from N = 4.6: samples 47.. do not exist, 0.0 at 5 does
  const auto f = fit_segregation_decay(N, S, opt);
  EXPECT_EQ(f.excluded, 1u);
  EXPECT_EQ(f.used, 39u);
  EXPECT_NEAR(f.k3(), 0.5, 1e-10);
}

TEST(DiagnosticsExponentialFit, TooFewPointsAboveTheFloorGiveNoRates) {
  // Mixed down to the floor after two samples: the automatic fit reports no segment, the fixed one refuses.
  const std::vector<double> N{0.0, 0.5, 1.0, 1.5}, S{0.8, 0.3, 0.05, 0.04};
  DecayFitOptions opt;
  opt.min_S = 0.1;
  const auto f = fit_segregation_decay(N, S, opt);
  EXPECT_TRUE(f.segments.empty());
  EXPECT_EQ(f.used, 2u);
  EXPECT_EQ(f.excluded, 2u);
  EXPECT_TRUE(std::isnan(f.k3()));
  EXPECT_THROW(fit_segregation_decay_fixed(N, S, 0, opt), tsesim::InputError);
}

TEST(DiagnosticsExponentialFit, RejectsBadInput) {
  const std::vector<double> N{0.0, 0.1, 0.1, 0.3}, S{1, 0.9, 0.8, 0.7};
  EXPECT_THROW(fit_segregation_decay(N, S), tsesim::InputError);
  const auto N2 = grid(0.1, 5);
  const auto S2 = decay(N2, 1.0, {0.5}, {});
  EXPECT_THROW(fit_segregation_decay_fixed(N2, S2, 2), tsesim::InputError);  // 5 points, 3 segments of 3
  EXPECT_THROW(fit_segregation_decay_fixed(N2, S2, 3), tsesim::InputError);
}
