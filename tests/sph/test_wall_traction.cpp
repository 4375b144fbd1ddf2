// The traction of the fluid on a wall is that of p − p_bg and the viscous stress: a uniform pressure has no force
// or torque on a closed wall, so the screws' torque (and with it P*) must not depend on the gauge p_bg, although the
// quadrature of p_bg over the particles next to a helical flank is not zero.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "sph/scene/element_scene.hpp"

namespace tsesim::sph {
namespace {

struct Torques {
  double total = 0.0, viscous = 0.0, background = 0.0;
};

// The screws' summed torque on the first rate evaluation of a lattice at rest at ρ0 (so p = p_bg everywhere),
// without the wall repulsion, so that the viscous stress is all the traction there is.
Torques screw_torques_at_rest(double background_pressure) {
  ElementRunOptions o;
  o.dx = 0.4e-3;
  o.packing_steps = 0;
  o.repulsion_r0_over_dx = 0.0;
  o.background_pressure = background_pressure;
  auto scene = make_element_scene(
      geometry::ElementGeometry::load(std::string(TSESIM_SOURCE_DIR) + "/tests/sph/data/wide_C15.json"), o);
  Simulation sim(scene.setup);
  Torques t;
  for (std::size_t k = 0; k < scene.setup.walls.size(); ++k) {
    if (scene.setup.walls[k]->angular_speed() == 0.0) continue;
    t.total += sim.wall_torque(k);
    t.viscous += sim.wall_torque_parts(k).viscous;
    t.background += sim.wall_torque_parts(k).background;
  }
  return t;
}

TEST(WallTraction, TheScrewTorqueDoesNotDependOnTheBackgroundPressure) {
  const Torques none = screw_torques_at_rest(0.0), high = screw_torques_at_rest(5000.0);
  std::printf("screw torque %.6g N m (viscous %.6g); p_bg 5000 Pa adds %.6g N m in the quadrature, left out\n",
              high.total, high.viscous, high.background);
  ASSERT_GT(std::abs(none.total), 0.0);  // the turning screws drag the resting fluid
  EXPECT_NEAR(high.total, none.total, 1e-9 * std::abs(none.total));
  EXPECT_NEAR(high.total, high.viscous, 1e-9 * std::abs(high.total));
  EXPECT_EQ(none.background, 0.0);
  // The left-out part is real: without the subtraction this torque would be 9.1 % larger (measured), and in a run,
  // where the layers ahead of a flank sit closer than those behind, more.
  EXPECT_GT(std::abs(high.background), 0.05 * std::abs(high.total));
}

}  // namespace
}  // namespace tsesim::sph
