#pragma once
// Packing of the initial particles against the walls, before the flow starts.
//
// Why: a cubic lattice leaves each particle next to a curved or helical wall at its own distance from it, and the
// half-space wall model balances the fluid's kernel sums only for particles arranged as next to a plane. From such a
// start the near-wall particles run away (measured: a Taylor–Couette gap and every element, tests/sph/data), while
// a start with every particle at Δx/2 from the wall (the rings of the validation cases) is stable.
// How: with the walls standing still and no body force, the particles move under a constant pressure p_pack (the
// densities are reset to ρ0 after every step, so the pressure is p_bg = p_pack everywhere and only the arrangement
// pushes them), with their velocities damped, until they sit where the fluid's kernel sums and the wall terms
// balance. The packed particles start the run at rest and at ρ0.
#include "sph/solver/simulation.hpp"

namespace tsesim::sph {

struct PackingOptions {
  int steps = 1000;
  double pressure = 2000.0;  // p_pack [Pa]
  double keep = 0.95;        // velocity kept per step
};

// `still` is the scene with its walls at rest (and its own particles); returns the packed particles, at rest, ρ0.
Particles pack_particles(Setup still, const PackingOptions& o);

}  // namespace tsesim::sph
