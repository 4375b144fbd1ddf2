// The figure-eight bore: exact distance to its two arcs and the cusps, sign, normal, area.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "sph/geometry/barrel.hpp"
#include "sph/geometry/profile.hpp"

namespace tsesim::geometry {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double D = 16.3e-3, a = 15.0e-3;

TEST(Barrel, DistanceMatchesDenseSamplingOfTheTwoBoreCircles) {
  const FigureEightBore bore(D, a);
  // The boundary: points of each circle that lie outside the other one (0.16 µm spacing).
  std::vector<Vec2> boundary;
  for (int i = 0; i < 300000; ++i) {
    const Vec2 u = unit_at(2.0 * pi * i / 300000);
    if (const Vec2 p = 0.5 * D * u; (p - Vec2(a, 0)).norm() >= 0.5 * D) boundary.push_back(p);
    if (const Vec2 p = Vec2(a, 0) + 0.5 * D * u; p.norm() >= 0.5 * D) boundary.push_back(p);
  }
  const double hc = std::sqrt(D * D / 4 - a * a / 4);
  boundary.push_back(Vec2(a / 2, hc));  // the cusps, where the sampled circles meet
  boundary.push_back(Vec2(a / 2, -hc));
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> ux(-9e-3, 24e-3), uy(-9e-3, 9e-3);
  int checked = 0;
  for (int k = 0; k < 400 && checked < 60; ++k) {
    const Vec2 q(ux(rng), uy(rng));
    const auto h = bore.nearest(q);
    if (std::abs(h.distance) > 1.0e-3 || std::abs(h.distance) < 2e-5) continue;
    double ref = 1e9;
    for (const auto& p : boundary) ref = std::min(ref, (p - q).norm());
    EXPECT_NEAR(std::abs(h.distance), ref, 1e-8) << q.transpose();
    EXPECT_EQ(h.distance > 0.0, q.norm() < 0.5 * D || (q - Vec2(a, 0)).norm() < 0.5 * D);
    ++checked;
  }
  EXPECT_EQ(checked, 60);
}

TEST(Barrel, NearTheCuspTheNearestPointIsTheCusp) {
  const FigureEightBore bore(D, a);
  const Vec2 cusp(a / 2, std::sqrt(D * D / 4 - a * a / 4));
  const Vec2 q = cusp - Vec2(0.0, 0.3e-3);  // in the fluid, straight below the upper cusp
  const auto h = bore.nearest(q);
  EXPECT_NEAR(h.distance, 0.3e-3, 1e-15);
  EXPECT_NEAR((h.normal - Vec2(0, -1)).norm(), 0.0, 1e-12);
}

TEST(Barrel, NormalIsTheGradientAndPointsIntoTheFluid) {
  const FigureEightBore bore(D, a);
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> ux(-9e-3, 24e-3), uy(-9e-3, 9e-3);
  const double h = 1e-9;
  int checked = 0;
  for (int k = 0; k < 500; ++k) {
    const Vec2 q(ux(rng), uy(rng));
    const Vec2 grad((bore.nearest(q + Vec2(h, 0)).distance - bore.nearest(q - Vec2(h, 0)).distance) / (2 * h),
                    (bore.nearest(q + Vec2(0, h)).distance - bore.nearest(q - Vec2(0, h)).distance) / (2 * h));
    if (std::abs(grad.norm() - 1.0) > 1e-5) continue;  // medial axis (the y = 0 line between the bores)
    EXPECT_LT((grad - bore.nearest(q).normal).norm(), 1e-5);
    ++checked;
  }
  EXPECT_GT(checked, 400);
}

TEST(Barrel, AreaClosedFormEqualsPolarIntegralAboutTheMidpoint) {
  const FigureEightBore bore(D, a);
  // The union of the bores is star-shaped about (a/2, 0): the ray leaves through the farther circle.
  const int n = 200000;
  double area = 0.0;
  for (int i = 0; i < n; ++i) {
    const Vec2 u = unit_at(2.0 * pi * (i + 0.5) / n);
    double r = 0.0;
    for (const Vec2& c : {Vec2(0, 0), Vec2(a, 0)}) {
      const Vec2 m = Vec2(a / 2, 0) - c;
      const double b = m.dot(u);
      r = std::max(r, -b + std::sqrt(b * b - m.squaredNorm() + D * D / 4));
    }
    area += 0.5 * r * r * 2.0 * pi / n;
  }
  EXPECT_NEAR(bore.area(), area, 1e-8 * area);
}

TEST(Barrel, RejectsCenterlineDistanceOutsideTheBore) {
  EXPECT_THROW(FigureEightBore(D, D), GeometryError);
  EXPECT_THROW(FigureEightBore(D, 0.0), GeometryError);
  EXPECT_NO_THROW(FigureEightBore(D, 0.99 * D));
}

}  // namespace
}  // namespace tsesim::geometry
