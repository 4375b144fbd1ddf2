// The tabulated helical distance (helical_table.hpp) against the exact helical wall it was built from, at random
// points and times within the kernel support of the surface, on both screws of the most twisted element (C10),
// a left-handed C20, and the default table spacing of element runs (Δx/20).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "geom_test_util.hpp"
#include "sph/geometry/helical_screw.hpp"
#include "sph/geometry/helical_table.hpp"

namespace tsesim::geometry {
namespace {

constexpr double kDx = 0.15e-3;
constexpr double kSupport = 2.4 * kDx * 1.01;  // 2h at h = 1.2 Δx, as element scenes ask

struct Errors {
  std::vector<double> distance, normal, velocity;
  double quantile(std::vector<double>& v, double q) const {
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(q * (v.size() - 1))];
  }
};

Errors compare(const ElementSpec& e, double spacing_over_dx) {
  const ElementGeometry g(testing::nano16_like(), e);
  const auto exact = g.walls(2.5, kSupport);
  const auto table = g.walls(2.5, kSupport, spacing_over_dx * kDx);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(-8.2e-3, 15.0e-3 + 8.2e-3), uy(-8.2e-3, 8.2e-3), uz(0.0, e.length),
      ut(0.0, 0.4);
  Errors out;
  const std::shared_ptr<const ScrewWall> pairs[2][2] = {{exact.screw1, table.screw1}, {exact.screw2, table.screw2}};
  while (out.distance.size() < 20000) {
    const Vec3 x(ux(rng), uy(rng), uz(rng));
    const double t = ut(rng);
    for (const auto& [ex, tab] : pairs) {
      const auto a = ex->sample(x, t);
      // The fluid side: inside the solid the field has a kink along the medial axis of each edge, and there only
      // the sign matters (a particle that far in has already been stopped by the guard).
      if (a.distance > kSupport || a.distance < 0.0) continue;
      const auto b = tab->sample(x, t);
      out.distance.push_back(std::abs(a.distance - b.distance) / kDx);
      out.normal.push_back((a.normal - b.normal).norm());
      out.velocity.push_back((a.velocity - b.velocity).norm() / (2.0 * std::numbers::pi * 2.5 * 8e-3));
    }
  }
  return out;
}

void expect_close(const ElementSpec& e) {
  auto err = compare(e, 0.05);
  // The wall model weighs the distance through kernel integrals of slope ~1/h: 1e-3 Δx is far below the lattice's
  // own noise. The tail is where a helical edge (the tip corners) curves the level sets at radius ~ the distance.
  EXPECT_LT(err.quantile(err.distance, 0.99), 1e-3);
  EXPECT_LT(err.quantile(err.distance, 1.0), 2e-2);
  EXPECT_LT(err.quantile(err.normal, 0.99), 2e-3);
  EXPECT_LT(err.quantile(err.velocity, 0.99), 1e-3);
}

TEST(HelicalTable, MatchesTheExactHelicalDistanceOnC10) { expect_close(testing::conveying(10e-3)); }

TEST(HelicalTable, MatchesTheExactHelicalDistanceOnALeftHandedC20) { expect_close(testing::conveying(20e-3, -1)); }

TEST(HelicalTable, ErrorShrinksWithTheSpacingAsBilinearInterpolationDoes) {
  // Bilinear interpolation errs by O(spacing²): halving the spacing must cut the typical error by about 4.
  auto coarse = compare(testing::conveying(15e-3), 0.2), fine = compare(testing::conveying(15e-3), 0.1);
  const double c = coarse.quantile(coarse.distance, 0.5), f = fine.quantile(fine.distance, 0.5);
  EXPECT_GT(c / f, 2.5);
  EXPECT_LT(c / f, 6.0);
}

TEST(HelicalTable, FarPointsGetTheRightSignAndALowerBound) {
  const ElementGeometry g(testing::nano16_like(), testing::conveying(15e-3));
  const auto exact = g.walls(2.5, kSupport), table = g.walls(2.5, kSupport, 0.05 * kDx);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ux(-8.2e-3, 23.2e-3), uy(-8.2e-3, 8.2e-3), uz(0.0, 30e-3);
  int far = 0;
  for (int i = 0; i < 5000; ++i) {
    const Vec3 x(ux(rng), uy(rng), uz(rng));
    const double a = exact.screw1->sample(x, 0.1).distance, b = table.screw1->sample(x, 0.1).distance;
    if (std::abs(a) <= kSupport) continue;
    ++far;
    EXPECT_EQ(a > 0, b > 0);
    EXPECT_GT(std::abs(b), kSupport);
  }
  EXPECT_GT(far, 1000);
}

}  // namespace
}  // namespace tsesim::geometry
