// With a skin, the rate evaluation skips the wall queries of particles that cannot have come within reach since the
// list was built (rates.cpp, wall_clearance_). Without a skin the list is built, and every wall queried, at every
// step: the two runs must move the same particles the same way, the skinned one with fewer queries.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "sph/scene/element_scene.hpp"
#include "sph/solver/simulation.hpp"
#include "support/particle_match.hpp"

namespace tsesim::sph {
namespace {

// A coarse C15 of the wide-clearance test machine with the library's numerics (p_bg 0, tension control, shifting,
// δ-SPH), under a body force so that the flow is not a drag flow alone.
ElementScene coarse_c15() {
  const auto g = geometry::ElementGeometry::load(std::string(TSESIM_SOURCE_DIR) + "/tests/sph/data/wide_C15.json");
  ElementRunOptions o;
  o.dx = 0.4e-3;
  o.background_pressure = 0.0;
  o.tensile_instability_control = true;
  o.shifting_over_tip_speed = 1.0;
  o.density_diffusion_delta = 0.1;
  o.hold_free_volume = true;
  o.fz = 100.0;
  o.packing_steps = 100;
  auto scene = make_element_scene(g, o);
  test::label_by_index(scene.setup.particles);
  return scene;
}

// The order of the sums changes with the lists, so the runs differ by round-off, which 400 steps of this viscous flow
// do not amplify near 1e-9 Δx (2e-13 Δx here). Skipping without the margin, so that particles coming within reach
// miss the faint edge of a wall's terms, parts them by 2.4e-9 Δx.
TEST(WallQuerySkip, FarParticlesSkipTheirWallsAndMoveAsWhenEveryWallIsQueried) {
  const ElementScene scene = coarse_c15();
  sph::Setup every_step = scene.setup;
  every_step.numerics.neighbour_skin_over_h = 0.0;
  Simulation queried(every_step), skipping(scene.setup);
  constexpr int steps = 400;
  for (int s = 0; s < steps; ++s) {
    queried.step();
    skipping.step();
  }
  const double n = static_cast<double>(queried.particles().size());
  std::printf("%.0f particles: %.3f of the queries skipped, %ld list builds, positions within %.2e dx\n", n,
              1.0 - skipping.wall_queries() / queried.wall_queries(), skipping.neighbour_list_builds(),
              test::largest_position_difference(queried.particles(), skipping.particles()) / scene.setup.numerics.dx);
  EXPECT_EQ(queried.wall_queries(), 3.0 * n * (steps + 1));  // every particle, wall and evaluation
  // Most of the channel lies beyond the reach of each wall plus the skip's margin.
  EXPECT_LT(skipping.wall_queries(), 0.6 * queried.wall_queries());
  EXPECT_GT(skipping.neighbour_list_builds(), 2);
  EXPECT_LT(test::largest_position_difference(queried.particles(), skipping.particles()), 1e-9 * scene.setup.numerics.dx);
  for (std::size_t w = 0; w < 3; ++w)
    EXPECT_NEAR(queried.wall_torque(w), skipping.wall_torque(w), 1e-9 * std::abs(queried.wall_torque(w)))
        << scene.setup.walls[w]->name();
}

}  // namespace
}  // namespace tsesim::sph
