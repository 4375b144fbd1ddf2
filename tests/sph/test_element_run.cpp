// The packed start (particle_packing.hpp) on a coarse, wide-clearance test element (tests/sph/data): from a plain
// lattice the near-wall particles run away within a few hundred steps, from the packed start they do not.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "sph/scene/element_scene.hpp"

namespace tsesim::sph {
namespace {

// Largest |ρ/ρ0 − 1| over the first `steps` steps of the turning screws, and whether every particle stayed.
double worst_density_deviation(int packing_steps, int steps) {
  const auto g = geometry::ElementGeometry::load(std::string(TSESIM_SOURCE_DIR) + "/tests/sph/data/wide_C15.json");
  ElementRunOptions o;
  o.dx = 0.4e-3;
  o.packing_steps = packing_steps;
  auto scene = make_element_scene(g, o);
  scene.setup.guard.max_density_deviation = 1.0;  // watch the deviation grow instead of stopping at 0.1
  Simulation sim(scene.setup);
  const std::size_t n = sim.particles().size();
  double worst = 0.0;
  for (int s = 0; s < steps; ++s) {
    sim.step();
    if (s % 10 == 0) worst = std::max(worst, sim.max_density_deviation());
  }
  EXPECT_EQ(sim.particles().size(), n);
  return worst;
}

TEST(ElementRun, PackedStartStaysNearRho0WhereALatticeStartRunsAway) {
  // Measured (printed below): 0.249 from the lattice, 0.0060 from the packed start (c = 20 m/s, Δx = 0.385 mm,
  // every lattice point in the fluid kept; with points within Δx/2 of a wall dropped they were 0.126 and 0.0038).
  const double lattice = worst_density_deviation(0, 300), packed = worst_density_deviation(1000, 300);
  std::printf("max |rho/rho0 - 1| over 300 steps: lattice start %.4f, packed start %.4f\n", lattice, packed);
  EXPECT_GT(lattice, 0.04);
  EXPECT_LT(packed, 0.02);
}

}  // namespace
}  // namespace tsesim::sph
