// The density diffusion of delta-SPH (Numerics::density_diffusion_delta): on a density wave in a periodic box at
// rest, continuity without it gives no rate at all, and with it the rate is delta h c times the Laplacian of the
// wave, -delta h c k^2 (rho - rho0).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sph/solver/simulation.hpp"

namespace tsesim::sph {
namespace {

constexpr double kDx = 1e-4, kRho = 1000.0, kAmplitude = 1e-3;
constexpr int kWave = 32, kThin = 8;  // lattice spacings: the wavelength along x, the periodic y and z extents

Setup density_wave(double delta) {
  Setup s;
  s.fluid.density = kRho;
  s.fluid.sound_speed = 20.0;
  s.numerics.dx = kDx;
  s.numerics.density_diffusion_delta = delta;
  s.box.hi = Vec3(kWave, kThin, kThin) * kDx;
  s.box.periodic = {true, true, true};
  const double k = 2.0 * std::numbers::pi / (kWave * kDx);
  for (int i = 0; i < kWave; ++i)
    for (int j = 0; j < kThin; ++j)
      for (int l = 0; l < kThin; ++l) {
        const double x = (i + 0.5) * kDx;
        s.particles.x.push_back(x);
        s.particles.y.push_back((j + 0.5) * kDx);
        s.particles.z.push_back((l + 0.5) * kDx);
        s.particles.rho.push_back(kRho * (1.0 + kAmplitude * std::sin(k * x)));
      }
  return s;
}

// The density rate's projection on sin(kx) over the amplitude of the wave, rho0 A.
double rate_per_amplitude(const Simulation& sim) {
  const auto& p = sim.particles();
  const double k = 2.0 * std::numbers::pi / (kWave * kDx);
  double num = 0.0, den = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double s = std::sin(k * p.x[i]);
    num += p.drho[i] * s;
    den += s * s;
  }
  return num / den / (kRho * kAmplitude);
}

TEST(DensityDiffusion, PlainContinuityLeavesADensityWaveAtRestAlone) {
  const Simulation sim(density_wave(0.0));
  for (double r : sim.particles().drho) EXPECT_EQ(r, 0.0);
}

// The SPH Laplacian on a lattice at h = 1.2 dx and k h = 0.24 is within a few percent of the exact one (the
// kernel sum of a lattice and the O((kh)^2) smoothing); 5 % would still catch a wrong factor of 2, h or c, and
// the sign (growth instead of decay) by far.
TEST(DensityDiffusion, DecaysADensityWaveAtDeltaHcKSquared) {
  const double delta = 0.1;
  const Simulation sim(density_wave(delta));
  const double k = 2.0 * std::numbers::pi / (kWave * kDx);
  const double exact = -delta * sim.h() * 20.0 * k * k;
  EXPECT_NEAR(rate_per_amplitude(sim) / exact, 1.0, 0.05);
}

}  // namespace
}  // namespace tsesim::sph
