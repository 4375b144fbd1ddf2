// The sample-box cut test against plane and cylinder walls whose intersection with the box is known exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "common/errors.hpp"
#include "sph/diagnostics/box_cut.hpp"
#include "sph/geometry/simple_walls.hpp"

namespace tsesim::diag {
namespace {

using geometry::Vec3;

// The box [0, 1 mm]^3 against one wall.
bool cuts_unit_box(const geometry::WallPtr& wall) {
  const geometry::WallSet walls{wall};
  return wall_cut_test(walls, 0.0)(Vec3::Zero(), Vec3::Constant(1e-3));
}

geometry::WallPtr floor_at(double y_m) {
  return std::make_shared<geometry::PlaneWall>("floor", Vec3(0, y_m, 0), Vec3::UnitY());
}

TEST(DiagnosticsBoxCut, ABoxWhollyInTheFluidNextToAWallIsKept) {
  // 0.1 mm above the floor: its centre is 0.6 mm from the wall, within the half diagonal (0.87 mm), which the
  // centre-distance rule took for a cut.
  EXPECT_FALSE(cuts_unit_box(floor_at(-0.1e-3)));
  EXPECT_FALSE(cuts_unit_box(floor_at(0.0)));  // touching the floor is not being cut by it
}

TEST(DiagnosticsBoxCut, ASolidSlabOrCornerInsideTheBoxCutsIt) {
  EXPECT_TRUE(cuts_unit_box(floor_at(0.1e-3)));  // 10 % of the box below the floor
  EXPECT_TRUE(cuts_unit_box(floor_at(0.5e-3)));
  EXPECT_TRUE(cuts_unit_box(floor_at(2e-3)));  // wholly inside the solid
  // The corner tetrahedron x + y + z < 0.3 mm (0.45 % of the box) holds the centre of the finest corner sub-box.
  const Vec3 n = Vec3::Ones().normalized();
  EXPECT_TRUE(cuts_unit_box(std::make_shared<geometry::PlaneWall>("corner", Vec3::Constant(0.1e-3), n)));
  // Moved out of the box the same plane leaves it whole.
  EXPECT_FALSE(cuts_unit_box(std::make_shared<geometry::PlaneWall>("corner", Vec3::Constant(-0.01e-3), n)));
}

TEST(DiagnosticsBoxCut, ABoreCutsOnlyTheBoxesItsSurfacePassesThrough) {
  // A bore of radius 2 mm about the z axis through (0, 0): the fluid is inside.
  const geometry::WallSet walls{
      std::make_shared<geometry::CylinderWall>("bore", Vec3::Zero(), Vec3::UnitZ(), 2e-3, false)};
  const auto cut = wall_cut_test(walls, 0.0);
  auto box_at = [&](double x_mm) { return cut(Vec3(x_mm * 1e-3, -0.5e-3, 0), Vec3((x_mm + 1) * 1e-3, 0.5e-3, 1e-3)); };
  // Its far corners at x = 0.95 mm lie at radius hypot(0.95, 0.5) = 1.07 mm: inside.
  EXPECT_FALSE(box_at(-0.05));
  // Outer face at x = 2.2 mm: the bore takes a cap 0.2 mm deep.
  EXPECT_TRUE(box_at(1.2));
  EXPECT_TRUE(box_at(1.5));
  // Outer face at x = 1.95 mm: only the corner edges, at radius hypot(1.95, 0.5) = 2.013 mm, reach 13 um into the
  // solid, less than the finest sub-box's reach; the stated limit of the test.
  EXPECT_FALSE(box_at(0.95));
}

TEST(DiagnosticsBoxCut, RefusesALevelCountOutsideItsRange) {
  const geometry::WallSet walls{floor_at(0.0)};
  EXPECT_THROW(wall_cut_test(walls, 0.0, -1), InputError);
  EXPECT_THROW(wall_cut_test(walls, 0.0, 7), InputError);
}

}  // namespace
}  // namespace tsesim::diag
