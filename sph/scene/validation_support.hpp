#pragma once
// What the exact-solution cases share: the fluid and spacing, the run to a steady state and the result record.
#include <functional>
#include <string>

#include "sph/scene/validation.hpp"
#include "sph/solver/simulation.hpp"

namespace tsesim::sph::validation {

inline constexpr double kPi = 3.14159265358979323846;

// Shared physical set-up: a melt-like fluid (rho0 = 1000 kg/m3, eta = 0.1 Pa s) at dx = 0.1 mm. The wall
// speed or body force is chosen for a reference velocity u_ref = 1 cm/s, so Re = u_ref W/nu <= 0.3 and the
// default c = 1 m/s keeps Mach at 0.01, density variations well below 1e-3 and the CFL step (Eq. 3.23) above
// the viscous one (Eq. 3.24).
inline constexpr double kDx = 1.0e-4, kRho = 1000.0, kEta = 0.1, kNu = kEta / kRho, kURef = 0.01;
inline constexpr int kThinLayers = 8;  // z extent in dx: the smallest periodic axis with 3 kernel supports (h = 1.2 dx)

Setup base_setup(const ValidationOptions& opt);

// Runs `viscous_times` viscous times (each `viscous_time_s`, W^2/nu of the gap W) and averages `sample` over the
// last fifth of the run, when the flow is steady.
struct RunStats {
  double mean = 0.0;
  double startup_residual = 0.0;  // ValidationResult::startup_residual
  long particles = 0, steps = 0;
  double seconds = 0.0, particle_steps_per_s = 0.0, pairs_per_s = 0.0;
};
RunStats run_and_average(Simulation& sim, double viscous_times, double viscous_time_s,
                         const std::function<double(const Simulation&)>& sample);

ValidationResult result(std::string name, std::string quantity, double measured, double exact, const RunStats& st);

}  // namespace tsesim::sph::validation
