// A short coarse run of a conveying element on the wide-clearance test machine (tests/sph/data, Δx = 0.4 mm, 1.5
// spacings across every gap): particles and fluid volume stay, and it pumps forward at f_z = 0.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "sph/scene/element_run.hpp"

namespace tsesim::sph {
namespace {

struct CoarseRun {
  ElementRunResult result;
  std::size_t particles_start = 0, particles_end = 0;
  double particle_volume_start = 0.0, particle_volume_end = 0.0;  // Σ m/ρ [m3]
  double fluid_volume = 0.0;                                      // A_free × cell length [m3]
  double plug_v_star = 0.0;  // V* if the fluid turned with the screws as a solid nut: A_free × lead / D³
};

double particle_volume(const Simulation& sim) {
  double v = 0.0;
  for (const double rho : sim.particles().rho) v += sim.mass() / rho;
  return v;
}

CoarseRun coarse_run(const std::string& element, double speed_rps, const ElementRunControl& control) {
  const auto g = geometry::ElementGeometry::load(std::string(TSESIM_SOURCE_DIR) + "/tests/sph/data/" + element);
  ElementRunOptions o;
  o.dx = 0.4e-3;
  o.speed_rps = speed_rps;
  auto scene = make_element_scene(g, o);
  Simulation sim(scene.setup);
  CoarseRun r;
  r.particles_start = sim.particles().size();
  r.particle_volume_start = particle_volume(sim);
  r.result = run_element(sim, scene, g, o, control);
  r.particles_end = sim.particles().size();
  r.particle_volume_end = particle_volume(sim);
  r.fluid_volume = scene.free_area * scene.cell_length;
  const auto& e = g.element();
  if (e.type == geometry::ElementType::conveying)
    r.plug_v_star = scene.free_area * e.pitch / std::pow(g.machine().barrel_bore, 3);
  std::printf("%s: %zu particles, V* = %.5f +- %.5f, P* = %.1f, %.3f rev, %ld steps, max |rho/rho0 - 1| = %.4f, "
              "particle volume / fluid volume = %.4f -> %.4f\n",
              element.c_str(), r.particles_start, r.result.v.average.mean, r.result.v.average.stderr_mean, r.result.p.average.mean,
              r.result.revolutions, r.result.steps, r.result.max_density_deviation,
              r.particle_volume_start / r.fluid_volume, r.particle_volume_end / r.fluid_volume);
  return r;
}

void expect_conserved(const CoarseRun& r) {
  EXPECT_EQ(r.particles_end, r.particles_start);
  // The start fills the free volume on average (element_scene.cpp keeps every lattice point in the fluid); the
  // run must not compress or expand it by more than the 1 % that c = 20 m/s allows for pressures of a few kPa
  // (ρ c² = 4e5 Pa).
  EXPECT_NEAR(r.particle_volume_start / r.fluid_volume, 1.0, 0.05);
  EXPECT_NEAR(r.particle_volume_end / r.particle_volume_start, 1.0, 0.01);
}

TEST(ElementFlow, ConveyingElementPumpsForwardAtZeroBodyForce) {
  // 9 τ: the slowest start-up mode has decayed to e^-9, and the run ends before the near-wall particle noise that
  // grows after about 6000 steps here (README, element runs) reaches the guard.
  ElementRunControl c;
  c.min_relaxation_times = 8.0;
  c.max_revolutions = 9.0 * 3.70e-3 * 2.5;  // τ = ρH²/(π²η) = 3.70 ms for H = 1.91 mm (checked below)
  const auto r = coarse_run("wide_C15.json", 2.5, c);
  EXPECT_NEAR(r.result.clock.relaxation, 3.70e-3, 0.02e-3);
  expect_conserved(r);
  // Drag flow: forward, resolved against its noise, and well below the solid-nut bound (a Newtonian drag flow
  // between plates carries half of it).
  EXPECT_GT(r.result.v.average.mean, 5.0 * r.result.v.average.stderr_mean);
  EXPECT_GT(r.result.v.average.mean, 0.2 * r.plug_v_star);
  EXPECT_LT(r.result.v.average.mean, 0.8 * r.plug_v_star);
  EXPECT_GT(r.result.p.average.mean, 0.0);
}

}  // namespace
}  // namespace tsesim::sph
