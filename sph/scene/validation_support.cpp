#include "sph/scene/validation_support.hpp"

#include <chrono>
#include <cmath>

namespace tsesim::sph::validation {

Setup base_setup(const ValidationOptions& opt) {
  Setup s;
  s.fluid.density = kRho;
  s.fluid.viscosity = kEta;
  s.fluid.sound_speed = opt.sound_speed;
  s.fluid.background_pressure = 0.0;
  s.numerics.dx = kDx;
  s.numerics.kernel = opt.kernel;
  s.numerics.wall_beta_max = opt.wall_beta_max;
  s.numerics.repulsion_r0_over_dx = opt.repulsion_r0_over_dx;
  s.numerics.density_diffusion_delta = opt.density_diffusion_delta;
  s.numerics.shifting_speed = opt.shifting_speed;
  s.numerics.tensile_instability_control = opt.tensile_instability_control;
  s.numerics.dt_factor = opt.dt_factor;
  s.numerics.gap = opt.gap;
  return s;
}

RunStats run_and_average(Simulation& sim, double viscous_times, double viscous_time_s,
                         const std::function<double(const Simulation&)>& sample) {
  const auto t0 = std::chrono::steady_clock::now();
  const double t_end = viscous_times * viscous_time_s;
  sim.require_steps_within_limit(t_end, "--viscous-times");
  const long steps = static_cast<long>(std::ceil(t_end / sim.dt()));
  const long average_from = steps - steps / 5;
  double sum = 0.0;
  long count = 0;
  for (long k = 0; k < steps; ++k) {
    sim.step();
    if (k >= average_from) {
      sum += sample(sim);
      ++count;
    }
  }
  RunStats r;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.mean = sum / static_cast<double>(count);
  // The slowest start-up mode across a gap W decays as exp(-pi^2 nu t / W^2); the average starts at 4/5 of the run.
  r.startup_residual = std::exp(-kPi * kPi * 0.8 * viscous_times);
  r.particles = static_cast<long>(sim.particles().size());
  r.steps = steps;
  r.particle_steps_per_s = sim.particle_steps() / r.seconds;
  r.pairs_per_s = sim.pair_interactions() / r.seconds;
  return r;
}

ValidationResult result(std::string name, std::string quantity, double measured, double exact,
                        const RunStats& st) {
  ValidationResult r;
  r.name = std::move(name);
  r.quantity = std::move(quantity);
  r.measured = measured;
  r.exact = exact;
  r.rel_error = std::abs(measured - exact) / std::abs(exact);
  r.particles = st.particles;
  r.steps = st.steps;
  r.seconds = st.seconds;
  r.particle_steps_per_s = st.particle_steps_per_s;
  r.pairs_per_s = st.pairs_per_s;
  r.startup_residual = st.startup_residual;
  r.settled = st.startup_residual <= kSettledResidual;
  return r;
}

}  // namespace tsesim::sph::validation
