// The bounds by which the solver skips the queries of far walls (sph/solver/rates.cpp): a wall's distance from a
// point moved by δ over a time τ is at least its distance before less |δ| + max_surface_speed() τ. Checked at random
// points and times on every wall of a conveying element (exact and tabulated screws) and of a kneading block.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>

#include "geom_test_util.hpp"

namespace tsesim::geometry {
namespace {

constexpr double kDx = 0.15e-3, kReach = 2.4 * 1.2 * kDx;
constexpr double kSpeedRevS = 2.5;

// The largest shortfall of the bound, in Δx, over points that start within a few spacings beyond the reach (those
// the solver skips or queries next to the skip's margin), each moved up to 2 Δx and waited up to the time the
// fastest surface takes for 2 Δx.
double largest_shortfall(const Wall& w) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> ux(-8.2e-3, 15.0e-3 + 8.2e-3), uy(-8.2e-3, 8.2e-3), uz(0.0, 30e-3),
      ut(0.0, 0.4), u(-1.0, 1.0), uf(0.0, 1.0);
  const double v = w.max_surface_speed();
  const double tau_max = 2.0 * kDx / (2.0 * std::numbers::pi * kSpeedRevS * 8.2e-3);
  double worst = -1.0;
  int checked = 0;
  for (int k = 0; k < 400000 && checked < 20000; ++k) {
    const Vec3 x(ux(rng), uy(rng), uz(rng));
    const double t = ut(rng);
    const double d = w.sample(x, t).distance;
    if (d < kReach || d > kReach + 4.0 * kDx) continue;
    const Vec3 delta = Vec3(u(rng), u(rng), u(rng)).normalized() * (2.0 * kDx * uf(rng));
    const double tau = tau_max * uf(rng);
    const double moved = w.sample(x + delta, t + tau).distance;
    worst = std::max(worst, (d - delta.norm() - v * tau - moved) / kDx);
    ++checked;
  }
  EXPECT_EQ(checked, 20000) << w.name() << ": too few points near the surface";
  return worst;
}

void expect_bounded(const ElementSpec& e, double table_spacing) {
  const ElementGeometry g(testing::nano16_like(), e);
  const auto walls = g.walls(kSpeedRevS, kReach + 8.0 * kDx, table_spacing);
  for (const auto& w : walls.all()) {
    // The tabulated distance follows the exact one to 1e-3 Δx (test_helical_table.cpp); the bound must hold to that.
    const double shortfall = largest_shortfall(*w);
    std::printf("%s%s: largest shortfall %.2e dx\n", w->name().c_str(), table_spacing > 0 ? " (tabulated)" : "", shortfall);
    EXPECT_LT(shortfall, 2e-3) << w->name() << (table_spacing > 0 ? " (tabulated)" : "");
  }
  // Turning screws do move their surfaces; the barrel does not.
  EXPECT_NEAR(walls.screw1->max_surface_speed(), 2.0 * std::numbers::pi * kSpeedRevS * walls.screw1->profile().tip_radius(),
              1e-12);
  EXPECT_EQ(walls.barrel->max_surface_speed(), 0.0);
}

TEST(WallSurfaceSpeed, BoundsHowFastTheDistanceToAConveyingElementsWallsFalls) {
  expect_bounded(testing::conveying(15e-3), 0.0);
  expect_bounded(testing::conveying(15e-3), 0.05 * kDx);
}

TEST(WallSurfaceSpeed, BoundsHowFastTheDistanceToAKneadingBlocksWallsFalls) {
  expect_bounded(testing::kneading(std::numbers::pi / 3.0, 5), 0.0);
}

}  // namespace
}  // namespace tsesim::geometry
