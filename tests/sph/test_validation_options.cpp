// The benchmark knobs of the validation cases (speed of sound, time-step factor, start) reach the solver, and
// `tsesim validate` refuses a time step beyond the limits.
#include <gtest/gtest.h>

#include "sph/scene/validation.hpp"
#include "support/run_tsesim.hpp"

namespace tsesim::sph {
namespace {

ValidationResult poiseuille_mean(double sound_speed, double dt_factor) {
  ValidationOptions opt;
  opt.resolution = 8;
  opt.viscous_times = 0.5;
  opt.sound_speed = sound_speed;
  opt.dt_factor = dt_factor;
  return run_validation("poiseuille", opt).at(0);
}

// At the default c = 1 m/s the viscous limit 0.125 h^2/nu = 1.8e-5 s sets the step, so halving the factor
// doubles the steps; at c = 4 m/s the CFL limit 0.25 h/c = 7.5e-6 s takes over: 2.4 times the steps.
TEST(ValidationOptions, TimeStepFactorAndSoundSpeedSetTheStep) {
  const auto base = poiseuille_mean(1.0, 1.0);
  const auto half = poiseuille_mean(1.0, 0.5);
  const auto stiff = poiseuille_mean(4.0, 1.0);
  EXPECT_NEAR(static_cast<double>(half.steps) / base.steps, 2.0, 0.01);
  EXPECT_NEAR(static_cast<double>(stiff.steps) / base.steps, 2.4, 0.01);
  // Neither knob may move the answer much at this Mach number (0.01 or less): the validated 8-across error is
  // 2.5 %, so 5 % bounds all three.
  for (const auto* r : {&base, &half, &stiff}) EXPECT_LT(r->rel_error, 0.05) << r->steps << " steps";
}

// The element scenes' start (every lattice point in the fluid, packed with the walls at rest) against the exact
// Taylor-Couette torque. Measured 5.5 % low at 8 across and 2.6 % at 16 (first order), against 1.9 % and 0.9 % from
// rings. The factor 0.25: at c = 1 m/s the viscous limit sets a step at which the wall repulsion cannot stop a
// lattice particle that starts on the wall (at c = 20 m/s, as in the element scenes, the CFL step can).
TEST(ValidationOptions, ElementStartGivesTheTaylorCouetteTorqueToFirstOrder) {
  ValidationOptions opt;
  opt.resolution = 8;
  opt.dt_factor = 0.25;
  opt.packed_lattice_start = true;
  const auto torque = run_validation("taylor_couette", opt).at(0);
  EXPECT_LT(torque.rel_error, 0.08) << torque.measured << " against " << torque.exact;
}

// The element library's numerics (the held volume, δ-SPH at 0.1, p_bg/(ρc²) = 0.0125) on the same start, at c = 1
// m/s: p_bg = 12.5 Pa, 4 times the inner wall's stress of 3.3 Pa. Measured 5.6 % low at 8 across and 2.0 % at 16.
// What this does not show: at the element runs' c = 20 m/s the same ratio is 5000 Pa, 1500 times the wall stress,
// and the torque comes out 171 % high (the next test's scheme does without p_bg).
// The element runs' start, held volume and δ-SPH at 8 across; p_bg is each test's own.
ValidationOptions element_numerics() {
  ValidationOptions opt;
  opt.resolution = 8;
  opt.dt_factor = 0.25;
  opt.packed_lattice_start = true;
  opt.hold_volume = true;
  opt.density_diffusion_delta = 0.1;
  return opt;
}

TEST(ValidationOptions, LibrarySettingsAtAViscousScaleBackgroundPressureGiveTheTaylorCouetteTorque) {
  ValidationOptions opt = element_numerics();
  opt.background_pressure_over_rho_c2 = 0.0125;
  const auto torque = run_validation("taylor_couette", opt).at(0);
  EXPECT_LT(torque.rel_error, 0.08) << torque.measured << " against " << torque.exact;
}

// Without a background pressure, with the tensile instability control and particle shifting at the flows' 1 cm/s,
// at c = 5 m/s (the CFL step a quarter of c = 20's cost): measured 3.9 % high and 3.3 % low. With p_bg = 1400 Pa
// instead (0.056 ρc², 420 times the wall stress, what the element runs have) the throughput is 90 % high.
TEST(ValidationOptions, WithoutBackgroundPressureTensileControlAndShiftingGiveTheExactAnnulusFlows) {
  ValidationOptions opt = element_numerics();
  opt.sound_speed = 5.0;
  opt.background_pressure_over_rho_c2 = 0.0;
  opt.repulsion_r0_over_dx = 0.125;
  opt.tensile_instability_control = true;
  opt.shifting_speed = 0.01;
  for (const char* c : {"annulus", "taylor_couette"}) {
    const auto r = run_validation(c, opt).at(0);
    EXPECT_LT(r.rel_error, 0.06) << c << ": " << r.measured << " against " << r.exact;
  }
}

TEST(ValidationOptions, CommandRejectsATimeStepBeyondTheLimits) {
  const auto r = testing::run_tsesim("validate poiseuille --resolution 8 --dt-factor 1.5");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--dt-factor"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace tsesim::sph
