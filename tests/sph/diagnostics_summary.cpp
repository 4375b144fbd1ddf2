#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sph/diagnostics/summary.hpp"

using namespace tsesim::diag;

namespace {

// A constant plus a whole-period ripple, sampled 20 times a period over 12 periods.
SeriesAnalysis steady(double value, double ripple) {
  std::vector<double> t, y;
  for (int i = 0; i < 240; ++i) {
    t.push_back(i * 0.005);
    y.push_back(value + ripple * ((i % 20) < 10 ? 1 : -1) + 1e-4 * ((i / 20) % 2 ? 1 : -1));
  }
  return analyse_series(t, y, 0.1, Tolerance{0.01, 0.0, 3});
}

}  // namespace

TEST(DiagnosticsSummary, ElementSummaryHoldsTheIssueFields) {
  const auto v = steady(0.12, 0.01), p = steady(5.0, 0.2);
  const auto j = element_summary(v, 4.0, p);
  EXPECT_NEAR(j["V_star"].get<double>(), 0.12, 1e-4);
  EXPECT_NEAR(j["P_star"].get<double>(), 5.0, 1e-4);
  EXPECT_GT(j["V_star_stderr"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(j["dp_star"].get<double>(), 4.0);
  EXPECT_NEAR(j["P_pump_star"].get<double>(), 4.0 * j["V_star"].get<double>(), 1e-15);
  EXPECT_NEAR(j["P_pump_star_stderr"].get<double>(), 4.0 * j["V_star_stderr"].get<double>(), 1e-15);
  EXPECT_NEAR(j["efficiency"].get<double>(), 4.0 * 0.12 / 5.0, 1e-4);
  EXPECT_TRUE(j["converged"].get<bool>());
  EXPECT_GE(j["V_star_series"]["periods"].get<int>(), 6);
}

TEST(DiagnosticsSummary, SegregationAndDecayFitStateTheirRules) {
  Segregation s;
  s.S = 0.5;
  s.S_species = {0.5, std::nan("")};
  s.boxes.total = 10, s.boxes.accepted = 7, s.boxes.too_few = 3;
  const auto j = segregation_json(s, BoxRule{27, 2}, 0.5e-3);
  EXPECT_EQ(j["boxes"]["rejected_too_few"], 3);
  EXPECT_EQ(j["S_species"].dump(), "[0.5,null]");  // NaN: a species absent from every box
  EXPECT_NE(j["rule"].get<std::string>().find("27.0 +- 2.0"), std::string::npos);
  const std::vector<double> N{0, 0.5, 1, 1.5, 2, 2.5};
  std::vector<double> S;
  for (double n : N) S.push_back(std::exp(-0.4 * n));
  const auto f = decay_fit_json(fit_segregation_decay(N, S));
  EXPECT_NEAR(f["k3"].get<double>(), 0.4, 1e-10);
  EXPECT_EQ(f["segments"].size(), 1u);
}
