#pragma once
// Particle state as structure of arrays, so the pair loop streams contiguous memory. The arrays are sized
// once; reordering by cell gathers into scratch arrays and swaps, so no step allocates.
#include <cstdint>
#include <vector>

namespace tsesim::sph {

struct Particles {
  // Position [m], velocity [m/s] (the half-step velocity between the two stages of a step), density [kg/m3].
  std::vector<double> x, y, z, vx, vy, vz, rho;
  // Predicted full-step velocity and density that the rates are evaluated with (Eq. 3.17).
  std::vector<double> vtx, vty, vtz, rhot;
  // Rates at the last evaluation: acceleration [m/s2], density rate [kg/m3/s]; pressure [Pa].
  std::vector<double> ax, ay, az, drho, p;
  // Tracer label, carried with the particle.
  std::vector<std::int32_t> label;

  std::size_t size() const { return x.size(); }
  void resize(std::size_t n);
};

}  // namespace tsesim::sph
