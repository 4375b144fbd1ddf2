// The fast-particle census on a synthetic set next to two plane walls with known answers.
#include <gtest/gtest.h>

#include <memory>

#include "sph/diagnostics/fast_particles.hpp"
#include "sph/geometry/simple_walls.hpp"

namespace tsesim::diag {
namespace {

TEST(DiagnosticsFastParticles, CountsOnlyTheFastOnesAndSplitsTheirMotionAtTheNearestWall) {
  using geometry::Vec3;
  // Floor y = 0 at rest, ceiling y = 1 mm sliding at 0.1 m/s along x.
  const geometry::WallSet walls{std::make_shared<geometry::PlaneWall>("floor", Vec3::Zero(), Vec3::UnitY()),
                                std::make_shared<geometry::PlaneWall>("ceiling", Vec3(0, 1e-3, 0), -Vec3::UnitY(),
                                                                      Vec3(0.1, 0, 0))};
  sph::Particles p;
  p.resize(3);
  const auto put = [&](std::size_t i, Vec3 x, Vec3 v) {
    p.x[i] = x.x(), p.y[i] = x.y(), p.z[i] = x.z();
    p.vx[i] = v.x(), p.vy[i] = v.y(), p.vz[i] = v.z();
  };
  put(0, {0, 0.1e-3, 0}, {0, 0.5, 0});      // 0.1 mm off the floor, bouncing along its normal
  put(1, {0, 0.8e-3, 0}, {0.5, 0, 0});      // 0.2 mm below the ceiling, 0.4 m/s along it relative to it
  put(2, {0, 0.5e-3, 0}, {0.05, 0.02, 0});  // slow
  const auto c = fast_particle_census(p, walls, 0.0, 0.2);
  EXPECT_EQ(c.count, 2u);
  EXPECT_NEAR(c.max_speed, 0.5, 1e-15);
  EXPECT_NEAR(c.mean_wall_distance, 0.15e-3, 1e-15);
  EXPECT_NEAR(c.mean_normal_speed, 0.25, 1e-15);      // (0.5 + 0) / 2
  EXPECT_NEAR(c.mean_tangential_speed, 0.2, 1e-15);   // (0 + 0.4) / 2
  EXPECT_EQ(fast_particle_census(p, walls, 0.0, 1.0).count, 0u);
}

}  // namespace
}  // namespace tsesim::diag
