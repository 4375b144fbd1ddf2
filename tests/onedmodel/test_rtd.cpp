#include <gtest/gtest.h>

#include <cmath>

#include "onedmodel/profiles.hpp"
#include "onedmodel/rtd.hpp"
#include "support.hpp"

using namespace tsesim::oned;

namespace {

struct Steady {
  Screw screw;
  std::unique_ptr<ProcessSimulation> sim;
  SimulationResult result;
};

std::unique_ptr<Steady> steady(const std::vector<std::string>& names, double K) {
  auto s = std::make_unique<Steady>();
  s->screw = build_screw(names, test::test_library(), Numerics{}.cell_length_m);
  s->sim = std::make_unique<ProcessSimulation>(s->screw, test::melt(), test::constant_die(K), Numerics{});
  s->result = s->sim->run({{{0.5 / 3600.0, 2.5}}});
  return s;
}

}  // namespace

TEST(ResidenceTime, MeanIsHoldupOverThroughputWithBackMixing) {
  // Filled zones in front of K60 and the left-handed element carry pressure back-flow against the drag.
  const auto s = steady({"C20", "C20", "K30", "K60", "C20", "C15", "C15-LH", "C20", "C10"}, 1.27e10);
  const auto& model = s->sim->model();
  const auto prof = evaluate_profiles(model, s->result.fill);
  const Rtd rtd = residence_time_distribution(model, s->result.fill);
  EXPECT_NEAR(rtd.recovered, 1.0, 1e-9);
  // Exact for balanced flows; the steady state balances every cell to 1e-7 of the throughput.
  ASSERT_LT(prof.max_imbalance, 1e-7);
  EXPECT_NEAR(rtd.mean_s / prof.mean_residence_s, 1.0, 1e-6);
  // The integrated curve agrees with the exact moments.
  double m0 = 0.0, m1 = 0.0, m2 = 0.0;
  for (std::size_t k = 1; k < rtd.t_s.size(); ++k) {
    const double dt = rtd.t_s[k] - rtd.t_s[k - 1];
    const auto trap = [&](auto f) { return 0.5 * dt * (f(k - 1) + f(k)); };
    m0 += trap([&](std::size_t j) { return rtd.E_per_s[j]; });
    m1 += trap([&](std::size_t j) { return rtd.t_s[j] * rtd.E_per_s[j]; });
    m2 += trap([&](std::size_t j) { return rtd.t_s[j] * rtd.t_s[j] * rtd.E_per_s[j]; });
  }
  EXPECT_NEAR(m0, 1.0, 1e-3);
  EXPECT_NEAR(m1 / rtd.mean_s, 1.0, 1e-3);
  EXPECT_NEAR((m2 - m1 * m1) / rtd.variance_s2, 1.0, 1e-2);
  EXPECT_NEAR(rtd.F.back(), 1.0, 1e-4);
}

TEST(ResidenceTime, CascadeOfEqualCellsHasTheErlangMoments) {
  // A starved screw of one element with an open end is a cascade of N equal stirred tanks in series
  // (no back-flow anywhere): mean τ, variance τ^2 / N.
  const auto s = steady(test::repeat("C20", 5), 0.0);
  const auto& model = s->sim->model();
  const Rtd rtd = residence_time_distribution(model, s->result.fill);
  const double tau = evaluate_profiles(model, s->result.fill).mean_residence_s;
  const double n = static_cast<double>(s->screw.cells());
  EXPECT_NEAR(rtd.mean_s / tau, 1.0, 1e-6);
  EXPECT_NEAR(rtd.variance_s2 / (tau * tau / n), 1.0, 1e-5);
}
