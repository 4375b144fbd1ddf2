#include "sph/scene/element_scene.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "common/errors.hpp"
#include "sph/scene/dense_start.hpp"
#include "sph/scene/lattice.hpp"
#include "sph/scene/particle_packing.hpp"

namespace tsesim::sph {

ThesisStart thesis_start(const std::string& id) {
  if (id == "C10") return {2000.0, 1.25, true};
  if (id == "C15" || id == "C15-SG") return {1400.0, 1.2, true};
  if (id == "C20") return {1800.0, 1.2, true};
  if (id == "K30") return {500.0, 1.15, true};
  if (id == "K60") return {600.0, 1.15, true};
  return {1400.0, 1.2, false};
}

namespace {

// The periodic cell: the element's period or the asked length, a whole number of periods and of spacings.
ElementScene element_cell(const geometry::ElementGeometry& g, const ElementRunOptions& o) {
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
  return sc;
}

// The walls of the screws turning at `speed_rps`. The wall terms need exact distances within the kernel support only
// (1 % margin); farther out a lower bound with the right sign is enough, and it skips the helical minimisation that
// dominates the run time.
geometry::ElementWalls element_walls(const geometry::ElementGeometry& g, const ElementRunOptions& o, double speed_rps,
                                     double dx) {
  return g.walls(speed_rps, 1.01 * 2.0 * o.h_over_dx * dx, o.wall_table_spacing_over_dx * dx);
}

void set_box_and_walls(const geometry::ElementGeometry& g, const ElementRunOptions& o, ElementScene& sc) {
  Setup& s = sc.setup;
  const auto fb = g.fluid_box();
  s.box.lo = {fb.lo.x(), fb.lo.y(), 0.0};
  s.box.hi = {fb.hi.x(), fb.hi.y(), sc.cell_length};
  s.box.periodic = {false, false, true};
  // Before the wall tables, which at a spacing too fine for the memory would exhaust it first.
  check_lattice_size(s.box, sc.dx);
  sc.walls = element_walls(g, o, o.speed_rps, sc.dx);
  s.walls = sc.walls.all();
}

// The fluid, with p_bg from Table 3.2 where the options leave it open; returns ρ_init/ρ0 of the start likewise.
double set_fluid(const geometry::ElementGeometry& g, const ElementRunOptions& o, ElementScene& sc) {
  Setup& s = sc.setup;
  s.fluid.density = o.density;
  s.fluid.viscosity = o.viscosity;
  s.fluid.sound_speed = o.sound_speed;
  const auto thesis = thesis_start(g.element().name);
  s.fluid.background_pressure = o.background_pressure >= 0 ? o.background_pressure : thesis.background_pressure;
  const double ratio = o.initial_density_ratio < 0 ? thesis.density_ratio : o.initial_density_ratio;
  if (o.hold_free_volume && ratio > 0.0)
    throw InputError("hold_free_volume: a plain-lattice start only; the dense start (initial density ratio > 0) already "
                     "carries the free volume's mass");
  sc.start_from_table = thesis.from_table && (o.background_pressure < 0 || o.initial_density_ratio < 0);
  return ratio;
}

void set_numerics(const geometry::ElementGeometry& g, const ElementRunOptions& o, double dx, Setup& s) {
  s.numerics.kernel = o.kernel;
  s.numerics.dx = dx;
  s.numerics.h_over_dx = o.h_over_dx;
  s.numerics.dt_factor = o.dt_factor;
  s.numerics.fixed_dt = o.fixed_dt;
  s.numerics.repulsion_r0_over_dx = o.repulsion_r0_over_dx;
  s.numerics.density_diffusion_delta = o.density_diffusion_delta;
  s.numerics.tensile_instability_control = o.tensile_instability_control;
  s.numerics.gap = o.gap;
  s.numerics.shifting_speed = o.shifting_over_tip_speed * std::numbers::pi * g.machine().barrel_bore * o.speed_rps;
  s.numerics.neighbour_skin_over_h = o.neighbour_skin_over_h;
  s.guard.max_density_deviation = o.max_density_deviation;
  s.body_force = {0.0, 0.0, -o.fz};
}

}  // namespace

void fill_element_scene(const geometry::ElementGeometry& g, const ElementRunOptions& o, double density_ratio,
                        ElementScene& sc) {
  Setup& s = sc.setup;
  if (density_ratio > 0.0) {
    auto start = fill_dense_start(s.box, s.walls, g.derived().free_area * sc.cell_length, sc.dx, o.density,
                                  density_ratio);
    s.particles = std::move(start.particles);
    sc.initial_density_ratio = start.initial_density / o.density;
    sc.initial_spacing = start.spacing;
    sc.initial_wall_distance = start.wall_distance;
    // The start is that far from ρ0 by construction; the guard's margin counts from there.
    s.guard.max_density_deviation += sc.initial_density_ratio - 1.0;
  } else {
    // Every lattice point in the fluid stands for the cube dx³ around it, so keeping them all fills the free volume
    // on average; the packing then moves those too close to a wall. Keeping only points dx/2 or more from a wall,
    // as a plane wall's lattice would, loses dx/2 of fluid along every wall of a curved one: the particles'
    // Σ m/ρ was 0.70 of A_free·L on the wide test element at Δx = 0.385 mm, and is 0.99 now.
    // A point on a wall's surface is not in the fluid: a cell of an odd number of spacings over two kneading discs
    // puts its middle lattice plane on a disc's end face, where the points inside the next disc's outline are at
    // distance 0, one round-off from inside the solid (K60 at Δx = 0.35 mm started with 2,300 of them).
    s.particles = fill_lattice(s.box, sc.dx, fluid_side_of(s.walls, 1e-9 * sc.dx));
    sc.initial_density_ratio = 1.0;
    sc.initial_spacing = sc.dx;
    sc.initial_wall_distance = 0.0;
  }
  if (s.particles.size() == 0) throw InputError("the element's fluid domain holds no particle at this spacing");
}

void pack_element_scene(const geometry::ElementGeometry& g, const ElementRunOptions& o, ElementScene& sc) {
  if (o.packing_steps <= 0) return;
  Setup still = sc.setup;
  still.walls = element_walls(g, o, 0.0, sc.dx).all();
  still.guard.max_density_deviation = 1.0;  // packing holds ρ0; only a particle inside a wall may stop it
  sc.setup.particles = pack_particles(std::move(still), {o.packing_steps, o.packing_pressure, 0.95});
}

ElementScene make_element_scene(const geometry::ElementGeometry& g, const ElementRunOptions& o) {
  ElementScene sc = element_cell(g, o);
  set_box_and_walls(g, o, sc);
  const double ratio = set_fluid(g, o, sc);
  set_numerics(g, o, sc.dx, sc.setup);
  fill_element_scene(g, o, ratio, sc);
  pack_element_scene(g, o, sc);
  if (o.hold_free_volume) {
    sc.initial_density_ratio = hold_lattice_volume(sc.setup, g.derived().free_area * sc.cell_length);
    sc.setup.guard.max_density_deviation += std::abs(sc.initial_density_ratio - 1.0);
  }
  return sc;
}

}  // namespace tsesim::sph
