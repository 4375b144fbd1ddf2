// The wall-proximity census on a synthetic set between two plane walls with known answers.
#include <gtest/gtest.h>

#include <memory>

#include "sph/diagnostics/wall_proximity.hpp"
#include "sph/geometry/simple_walls.hpp"

namespace tsesim::diag {
namespace {

TEST(DiagnosticsWallProximity, CountsParticlesInClearancesAndNextToTheirNearestWall) {
  using geometry::Vec3;
  // A gap of 0.3 mm between a floor y = 0 and a ceiling y = 0.3 mm, and a third wall far off at x = 5 mm.
  const geometry::WallSet walls{std::make_shared<geometry::PlaneWall>("floor", Vec3::Zero(), Vec3::UnitY()),
                                std::make_shared<geometry::PlaneWall>("ceiling", Vec3(0, 0.3e-3, 0), -Vec3::UnitY()),
                                std::make_shared<geometry::PlaneWall>("side", Vec3(5e-3, 0, 0), -Vec3::UnitX())};
  sph::Particles p;
  p.resize(3);
  const double y[3] = {0.05e-3, 0.15e-3, 0.25e-3};
  for (std::size_t i = 0; i < 3; ++i) p.x[i] = 0.0, p.y[i] = y[i], p.z[i] = 0.0;
  // Reach 0.2 mm: only the middle one is within it of two walls (0.15, 0.15); the others are 0.25 mm from the far one.
  // Spacing 0.4 mm: 0.05 mm is within a quarter of it (two particles), 0.15 mm within a half (all three).
  const auto c = wall_proximity_census(p, walls, 0.0, 0.2e-3, 0.4e-3);
  EXPECT_EQ(c.in_clearances, 1u);
  EXPECT_NEAR(c.mean_clearance, 0.3e-3, 1e-15);
  EXPECT_EQ(c.within_quarter_spacing, 2u);
  EXPECT_EQ(c.within_half_spacing, 3u);
  // Reach 0.3 mm takes all three, and each sees the whole gap; at 0.1 mm none.
  const auto all = wall_proximity_census(p, walls, 0.0, 0.3e-3, 0.4e-3);
  EXPECT_EQ(all.in_clearances, 3u);
  EXPECT_NEAR(all.mean_clearance, 0.3e-3, 1e-15);
  EXPECT_EQ(wall_proximity_census(p, walls, 0.0, 0.1e-3, 0.4e-3).in_clearances, 0u);
}

TEST(DiagnosticsWallProximity, TheNearWallVolumeOfAChannelIsTwiceItsAreaTimesTheThickness) {
  using geometry::Vec3;
  // A 1 mm channel in a 2 x 1 x 2 mm box: the fluid within 0.1 mm of a wall is 2 x 0.1 mm x 4 mm^2 = 0.8 mm^3.
  const geometry::WallSet walls{std::make_shared<geometry::PlaneWall>("floor", Vec3::Zero(), Vec3::UnitY()),
                                std::make_shared<geometry::PlaneWall>("ceiling", Vec3(0, 1e-3, 0), -Vec3::UnitY())};
  sph::Box box;
  box.hi = {2e-3, 1e-3, 2e-3};
  // 200,000 points, of which a fifth fall in the layer: a binomial standard error of 0.5 %; 2 % is four of them.
  EXPECT_NEAR(near_wall_volume(walls, box, 0.0, 0.1e-3, 200000), 0.8e-9, 0.02 * 0.8e-9);
}

}  // namespace
}  // namespace tsesim::diag
