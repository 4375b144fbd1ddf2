#include "sph/scene/element_scene.hpp"

#include <cmath>

#include <fmt/format.h>

#include "common/errors.hpp"
#include "sph/scene/lattice.hpp"

namespace tsesim::sph {

BackgroundPressure thesis_background_pressure(const std::string& id) {
  if (id == "C10") return {2000.0, true};
  if (id == "C15" || id == "C15-SG") return {1400.0, true};
  if (id == "C20") return {1800.0, true};
  if (id == "K30") return {500.0, true};
  if (id == "K60") return {600.0, true};
  return {1400.0, false};
}

ElementScene make_element_scene(const geometry::ElementGeometry& g, const ElementRunOptions& o) {
  const auto d = g.derived();
  const double h = o.h_over_dx * o.dx;
  const double L = o.cell_length > 0 ? o.cell_length : d.period;
  const double periods = L / d.period;
  if (std::abs(periods - std::round(periods)) > 1e-6 || std::round(periods) < 1)
    throw InputError(fmt::format("cell length {:.6g} mm is not a whole number of the element's period {:.6g} mm: the "
                                 "periodic cell would not match itself across the seam",
                                 L * 1e3, d.period * 1e3));
  const long nz = std::lround(L / o.dx);
  if (static_cast<double>(nz) * o.dx < 6.0 * h)
    throw InputError(fmt::format("cell length {:.6g} mm holds less than three kernel supports at dx = {:.6g} mm", L * 1e3,
                                 o.dx * 1e3));

  ElementScene sc;
  sc.cell_length = L;
  sc.dx = L / static_cast<double>(nz);
  sc.free_area = d.free_area;
  // The wall terms need exact distances within the kernel support only (1 % margin); farther out a lower bound with
  // the right sign is enough, and it skips the helical minimisation that dominates the run time.
  sc.walls = g.walls(o.speed_rps, 1.01 * 2.0 * o.h_over_dx * sc.dx);

  Setup& s = sc.setup;
  const auto fb = g.fluid_box();
  s.box.lo = {fb.lo.x(), fb.lo.y(), 0.0};
  s.box.hi = {fb.hi.x(), fb.hi.y(), L};
  s.box.periodic = {false, false, true};
  s.walls = sc.walls.all();
  s.fluid.density = o.density;
  s.fluid.viscosity = o.viscosity;
  s.fluid.sound_speed = o.sound_speed;
  const auto pbg = thesis_background_pressure(g.element().name);
  s.fluid.background_pressure = o.background_pressure >= 0 ? o.background_pressure : pbg.value;
  sc.pbg_from_table = o.background_pressure < 0 && pbg.from_table;
  s.numerics.kernel = o.kernel;
  s.numerics.dx = sc.dx;
  s.numerics.h_over_dx = o.h_over_dx;
  s.numerics.dt_factor = o.dt_factor;
  s.numerics.fixed_dt = o.fixed_dt;
  s.body_force = {0.0, 0.0, -o.fz};
  // Lattice points closer than dx/2 to a wall would sit where a plane wall's lattice has none.
  s.particles = fill_lattice(s.box, sc.dx, fluid_side_of(s.walls, 0.5 * sc.dx));
  if (s.particles.size() == 0) throw InputError("the element's fluid domain holds no particle at this spacing");
  return sc;
}

}  // namespace tsesim::sph
