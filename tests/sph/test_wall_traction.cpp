// The screws' traction is the reaction of the wall's forces on the fluid, p_bg included: what the fluid feels is
// what the screws must supply. The quadrature of a uniform p_bg over the particles next to a helical flank is not
// zero (its exact value is), so its share is reported apart; these tests pin that the parts add up and that the
// p_bg share is the linear gauge term it should be.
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
// without the wall repulsion, so that the traction is the viscous one and p_bg's.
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

TEST(WallTraction, TheScrewTorqueIsTheViscousAndTheBackgroundPressureParts) {
  const Torques none = screw_torques_at_rest(0.0), half = screw_torques_at_rest(2500.0),
                high = screw_torques_at_rest(5000.0);
  std::printf("screw torque %.6g N m: viscous %.6g, p_bg 5000 Pa's quadrature %.6g\n", high.total, high.viscous,
              high.background);
  ASSERT_GT(std::abs(none.viscous), 0.0);  // the turning screws drag the resting fluid
  EXPECT_EQ(none.background, 0.0);
  // The viscous stress does not see the gauge; the p_bg part is linear in it; together they are the torque.
  EXPECT_NEAR(high.viscous, none.viscous, 1e-9 * std::abs(none.viscous));
  EXPECT_NEAR(high.background, 2.0 * half.background, 1e-9 * std::abs(high.background));
  EXPECT_NEAR(high.total, high.viscous + high.background, 1e-9 * std::abs(high.total));
  // The quadrature error is real: 9.1 % of the drag at rest here (measured), more in a run.
  EXPECT_GT(std::abs(high.background), 0.05 * std::abs(high.total));
}

}  // namespace
}  // namespace tsesim::sph
