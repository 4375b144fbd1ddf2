#pragma once
// One fully filled screw element as an SPH scene (Bauer 2016 §3.3): the element's fluid domain filled on a lattice,
// both screws turning at n, periodic along the axis, a body force −f_z e_z standing for the back-pressure.
#include <string>

#include "sph/geometry/element_geometry.hpp"
#include "sph/solver/simulation.hpp"

namespace tsesim::sph {

// Defaults are Bauer 2016's (§3.3.3); every one can be overridden.
struct ElementRunOptions {
  double speed_rps = 2.5;            // n = 150/min
  double density = 1000.0;           // rho0 [kg/m3]
  double viscosity = 0.1;            // eta [Pa s]
  double sound_speed = 20.0;         // c [m/s]
  double dx = 1.5e-4;                // nominal particle spacing [m]; adjusted so the periodic cell holds whole spacings
  double h_over_dx = 1.2;
  double background_pressure = -1;   // p_bg [Pa]; < 0: Table 3.2's value for the element (thesis_start)
  // ρ_init/ρ0 of the dense start (dense_start.hpp); < 0: Table 3.2's ρ_0 / ρ; 0: a plain lattice at Δx kept Δx/2
  // from the walls. Plain is the default: in our coarse tests (tests/sph/data, Δx = 0.4 mm) Bauer 2016's dense start
  // expands too violently for the guard, and at Δx = 0.15 mm the plain lattice runs.
  double initial_density_ratio = 0.0;
  // Plain lattice only: give the particles the mass of the free volume, ρ0 V_free / N, start them at ρ = m/Δx³
  // (each stands for its lattice cube), and hold Σ m/ρ at V_free during the run (Setup::fluid_volume). The lattice
  // fills V_free only on average (N Δx³ = 0.969 V_free for the wide K60 at Δx = 0.4 mm); without this the fluid
  // ends that much below ρ0 once it has spread into every corner, and the mean pressure drifts below p_bg.
  bool hold_free_volume = false;
  double fz = 0.0;                   // opposing specific body force [m/s2]
  double cell_length = 0.0;          // simulated axial length [m]; 0: the element's shortest period
  double dt_factor = 1.0;
  double fixed_dt = 0.0;             // [s]; 0: from the limits of Eqs. 3.23-3.25
  KernelKind kernel = KernelKind::cubic_spline;
  // Conveying screws read their distances from a table of this spacing / dx (geometry/helical_table.hpp);
  // 0: the exact helical minimisation at every query.
  double wall_table_spacing_over_dx = 0.05;
  // Numerics::neighbour_skin_over_h: how often the neighbour lists are rebuilt, not what they hold, so not a run input.
  double neighbour_skin_over_h = Numerics{}.neighbour_skin_over_h;
  // Range of the wall repulsion / dx (Numerics::repulsion_r0_over_dx). Half the solver's default: at 0.25, C10 at
  // Δx = 0.25 mm beyond back-flow was stopped by the guard in the tip gap (0.6 Δx wide) after 7,730 steps; at 0.125
  // it runs. The near-wall failure is delayed, not gone: C20's back-flow point at 0.125 stopped after 14,290 steps
  // (docs/element-runs-log.md). The exact torque and throughput from
  // the packed start move by 0.5 % (2.6 -> 3.1 % and 1.4 -> 1.9 %), C15's V* by -2 %, its P* not at all.
  double repulsion_r0_over_dx = 0.125;
  // Numerics::density_diffusion_delta (delta-SPH); 0: Bauer 2016's plain continuity.
  double density_diffusion_delta = 0.0;
  // Particle shifting (Numerics::shifting_speed) at this multiple of the screws' tip speed π D n; 0: none.
  double shifting_over_tip_speed = 0.0;
  bool tensile_instability_control = false;  // Numerics::tensile_instability_control
  GapModel gap;                              // Numerics::gap
  // The guard's limit on max |ρ/ρ0 − 1| over all particles (GuardLimits). Not a run input: a run that finishes is the
  // same whatever its guard.
  double max_density_deviation = GuardLimits{}.max_density_deviation;
  // Packing of the start against the walls standing still (particle_packing.hpp); 0 steps: none.
  int packing_steps = 1000;
  double packing_pressure = 2000.0;  // [Pa]
};

// Table 3.2's p_bg and start density ρ_0 for Bauer 2016's elements by ID (C10, C15, C20, K30, K60; C15-SG as C15),
// else C15's (1400 Pa, 1200 kg/m3) with `from_table` false so the caller can say so. Table 3.2's ρ_0 is the density
// of the initial lattice (§3.2: a denser start that relaxes to ρ = 1000 kg/m3), so it enters as the ratio ρ_0 / ρ.
struct ThesisStart {
  double background_pressure;  // [Pa]
  double density_ratio;
  bool from_table;
};
ThesisStart thesis_start(const std::string& element_id);

struct ElementScene {
  geometry::ElementWalls walls;
  Setup setup;
  double cell_length;   // [m], a whole number of spacings
  double dx;            // the spacing actually used [m]
  double free_area;     // A_free [m2]
  bool start_from_table;       // p_bg and ρ_init/ρ0 come from Table 3.2
  double initial_density_ratio;
  double initial_spacing;      // Δx_init [m]
  double initial_wall_distance;  // [m]
};

// Throws InputError when the options cannot make a scene (a cell shorter than three kernel supports, a cell that
// is not a whole number of element periods).
ElementScene make_element_scene(const geometry::ElementGeometry& g, const ElementRunOptions& o);

// The stages of make_element_scene that place the particles, on a scene whose cell, walls and fluid are set.
// Fill: the start lattice, dense at `density_ratio` ρ0 (dense_start.hpp) or, at 0, plain at dx; throws InputError where
// the fluid domain holds no particle.
void fill_element_scene(const geometry::ElementGeometry& g, const ElementRunOptions& o, double density_ratio,
                        ElementScene& sc);
// Packing: o.packing_steps steps of the start against the walls standing still (particle_packing.hpp); none at 0.
void pack_element_scene(const geometry::ElementGeometry& g, const ElementRunOptions& o, ElementScene& sc);

}  // namespace tsesim::sph
