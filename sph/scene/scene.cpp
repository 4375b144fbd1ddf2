#include "sph/scene/scene.hpp"

#include <cmath>
#include <memory>

#include <fmt/format.h>

#include "common/config.hpp"
#include "sph/geometry/simple_walls.hpp"
#include "sph/scene/lattice.hpp"

namespace tsesim::sph {

namespace {

using config::Node;
using config::Range;
constexpr double kMm = 1e-3;
constexpr double kPi = 3.14159265358979323846;

Vec3 vec3(const Node& n, std::string_view key, double scale, Range r = Range::any()) {
  const auto v = n.numbers(key, r, 3);
  if (v.size() != 3) n.fail(key, fmt::format("expected 3 numbers (x, y, z), found {}", v.size()));
  return Vec3(v[0], v[1], v[2]) * scale;
}

Vec3 vec3_or(const Node& n, std::string_view key, double scale) {
  return n.has(key) ? vec3(n, key, scale) : Vec3::Zero();
}

Vec3 direction(const Node& n, std::string_view key) {
  const Vec3 d = vec3(n, key, 1.0);
  if (!(d.norm() > 0.0)) n.fail(key, "expected a non-zero direction");
  return d.normalized();
}

// A wall faster than the guard's Mach limit drives the flow past it at once: such a scene is refused as read,
// naming the key, rather than run into a stop (or, within one guard interval, into NaN).
void require_wall_speed(const Node& w, std::string_view key, double speed, double max_speed) {
  if (speed > max_speed)
    w.fail(key, fmt::format("expected a wall speed of at most max_mach x sound speed = {:.4g} m/s (weak "
                            "compressibility), found {:.4g} m/s",
                            max_speed, speed));
}

geometry::WallPtr load_wall(const Node& w, double max_speed) {
  const std::string type = w.choice("type", {"plane", "cylinder"});
  const std::string name = w.string("name");
  geometry::WallPtr wall;
  if (type == "plane") {
    const Vec3 velocity = vec3_or(w, "velocity_m_s", 1.0);
    require_wall_speed(w, "velocity_m_s", velocity.stableNorm(), max_speed);
    wall = std::make_shared<geometry::PlaneWall>(name, vec3(w, "point_mm", kMm), direction(w, "normal"), velocity);
  } else {
    const double omega = w.number_or("speed_rpm", 0.0) * 2.0 * kPi / 60.0;
    const double radius = w.number("radius_mm", Range::positive()) * kMm;
    require_wall_speed(w, "speed_rpm", std::abs(omega) * radius, max_speed);
    wall = std::make_shared<geometry::CylinderWall>(name, vec3(w, "axis_point_mm", kMm), direction(w, "axis_direction"),
                                                    radius, w.choice("fluid", {"outside", "inside"}) == "outside", omega);
  }
  w.done();
  return wall;
}

}  // namespace

Scene load_scene(const std::filesystem::path& path) {
  const Node root = config::load(path);
  root.allow("note");
  Scene sc;
  sc.file = path.string();
  Setup& s = sc.setup;

  const Node fl = root.object("fluid");
  s.fluid.density = fl.number("density_kg_m3", Range::positive());
  s.fluid.viscosity = fl.number("viscosity_Pa_s", Range::positive());
  s.fluid.sound_speed = fl.number("sound_speed_m_s", Range::positive());
  s.fluid.gamma = fl.number_or("tait_gamma", 7.0, Range::closed(1.0, 10.0));
  s.fluid.background_pressure = fl.number_or("background_pressure_Pa", 0.0, Range::non_negative());
  fl.done();

  const Node nm = root.object("numerics");
  s.numerics.dx = nm.number("dx_mm", Range::positive()) * kMm;
  s.numerics.kernel = kernel_from_name(nm.choice_or("kernel", "cubic_spline", {"cubic_spline", "wendland_c2"}));
  s.numerics.h_over_dx = nm.number_or("h_over_dx", 1.2, Range::closed(1.0, 2.0));
  s.numerics.dt_factor = nm.number_or("dt_factor", 1.0, Range::open_closed(0.0, 1.0));
  s.numerics.fixed_dt = nm.number_or("dt_s", 0.0, Range::non_negative());
  s.numerics.wall_beta_max = nm.number_or("wall_beta_max", 5.0, Range::closed(1.0, 20.0));
  s.numerics.repulsion_r0_over_dx = nm.number_or("repulsion_r0_over_dx", 0.25, Range::closed(0.0, 1.0));
  s.numerics.density_diffusion_delta = nm.number_or("density_diffusion_delta", 0.0, Range::closed(0.0, 1.0));
  s.numerics.neighbour_skin_over_h = nm.number_or("neighbour_skin_over_h", Numerics{}.neighbour_skin_over_h, Range::closed(0.0, 1.0));
  s.numerics.ap_eps_negative = nm.number_or("artificial_pressure_eps_negative", 0.2, Range::closed(0.0, 1.0));
  s.numerics.ap_eps_positive = nm.number_or("artificial_pressure_eps_positive", 0.01, Range::closed(0.0, 1.0));
  s.numerics.ap_exponent = static_cast<int>(nm.integer_or("artificial_pressure_exponent", 4, 1, 8));
  nm.done();

  if (const auto g = root.object_if("guard")) {
    s.guard.max_density_deviation = g->number_or("max_density_deviation", 0.1, Range::open_closed(0.0, 1.0));
    s.guard.max_mach = g->number_or("max_mach", 0.5, Range::open_closed(0.0, 1.0));
    s.guard.max_kinetic_growth = g->number_or("max_kinetic_growth", 100.0, Range::open(1.0, 1e12));
    s.guard.check_interval = static_cast<int>(g->integer_or("check_interval_steps", 10, 1, 100000));
    g->done();
  }

  const Node bx = root.object("box");
  s.box.lo = vec3(bx, "lo_mm", kMm);
  s.box.hi = vec3(bx, "hi_mm", kMm);
  for (int a = 0; a < 3; ++a)
    if (!(s.box.hi[a] > s.box.lo[a])) bx.fail("hi_mm", fmt::format("expected hi > lo on axis {}", "xyz"[a]));
  const std::string periodic = bx.string_or("periodic_axes", "");
  for (char c : periodic) {
    if (c < 'x' || c > 'z') bx.fail("periodic_axes", "expected a string of the letters x, y, z");
    s.box.periodic[c - 'x'] = true;
  }
  bx.done();

  for (const auto& w : root.objects("walls")) s.walls.push_back(load_wall(w, s.guard.max_mach * s.fluid.sound_speed));
  s.body_force = vec3_or(root, "body_force_m_s2", 1.0);

  double min_distance = 0.0;
  if (const auto f = root.object_if("fill")) {
    min_distance = f->number_or("min_wall_distance_over_dx", 0.0, Range::closed(0.0, 2.0)) * s.numerics.dx;
    f->done();
  }

  int tracer_axis = -1, tracer_slabs = 1;
  if (const auto tr = root.object_if("tracers")) {
    tracer_axis = tr->choice("axis", {"x", "y", "z"})[0] - 'x';
    tracer_slabs = static_cast<int>(tr->integer("slabs", 1, 1000));
    tr->done();
  }

  sc.duration = root.number("duration_s", Range::positive());
  const Node out = root.object("output");
  sc.output.interval = out.number("interval_s", Range::positive());
  sc.output.vtk = out.boolean_or("vtk", false);
  sc.output.vtk_interval = out.number_or("vtk_interval_s", sc.output.interval, Range::positive());
  sc.output.checkpoint_interval = out.number_or("checkpoint_interval_s", 0.0, Range::non_negative());
  out.done();
  root.done();

  try {
    s.particles = fill_lattice(s.box, s.numerics.dx, fluid_side_of(s.walls, min_distance));
  } catch (const InputError& e) {
    root.fail_here(e.what());  // the lattice's limits concern the box and dx together: the file names both
  }
  if (s.particles.size() == 0) root.fail("box", "expected a fluid domain that holds particles; the lattice found none");
  if (tracer_axis >= 0) label_slabs(s.particles, s.box, tracer_axis, tracer_slabs);

  sc.resolved = root.raw();
  sc.resolved["resolved_SI"] = {{"dx_m", s.numerics.dx},
                                {"h_m", s.numerics.dx * s.numerics.h_over_dx},
                                {"particles", s.particles.size()},
                                {"body_force_m_s2", {s.body_force.x(), s.body_force.y(), s.body_force.z()}}};
  return sc;
}

}  // namespace tsesim::sph
