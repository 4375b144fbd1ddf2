#pragma once
// One fully filled screw element as an SPH scene (thesis §3.3): the element's fluid domain filled on a lattice,
// both screws turning at n, periodic along the axis, a body force −f_z e_z standing for the back-pressure.
#include <string>

#include "sph/geometry/element_geometry.hpp"
#include "sph/solver/simulation.hpp"

namespace tsesim::sph {

// Defaults are the thesis' (§3.3.3); every one can be overridden.
struct ElementRunOptions {
  double speed_rps = 2.5;            // n = 150/min
  double density = 1000.0;           // rho0 [kg/m3]
  double viscosity = 0.1;            // eta [Pa s]
  double sound_speed = 20.0;         // c [m/s]
  double dx = 1.5e-4;                // nominal particle spacing [m]; adjusted so the periodic cell holds whole spacings
  double h_over_dx = 1.2;
  double background_pressure = -1;   // p_bg [Pa]; < 0: Table 3.2's value for the element (thesis_background_pressure)
  double fz = 0.0;                   // opposing specific body force [m/s2]
  double cell_length = 0.0;          // simulated axial length [m]; 0: the element's shortest period
  double dt_factor = 1.0;
  double fixed_dt = 0.0;             // [s]; 0: from the limits of Eqs. 3.23-3.25
  KernelKind kernel = KernelKind::cubic_spline;
};

// Table 3.2's p_bg for the thesis' elements by ID (C10, C15, C20, K30, K60; C15-SG as C15), else 1400 Pa
// (the C15 value) with `from_table` false so the caller can say so.
struct BackgroundPressure {
  double value;
  bool from_table;
};
BackgroundPressure thesis_background_pressure(const std::string& element_id);

struct ElementScene {
  geometry::ElementWalls walls;
  Setup setup;
  double cell_length;   // [m], a whole number of spacings
  double dx;            // the spacing actually used [m]
  double free_area;     // A_free [m2]
  bool pbg_from_table;
};

// Throws InputError when the options cannot make a scene (a cell shorter than three kernel supports, a cell that
// is not a whole number of element periods).
ElementScene make_element_scene(const geometry::ElementGeometry& g, const ElementRunOptions& o);

}  // namespace tsesim::sph
