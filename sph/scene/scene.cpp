#include "sph/scene/scene.hpp"

#include <cmath>
#include <algorithm>
#include <memory>
#include <optional>

#include <fmt/format.h>

#include "common/config.hpp"
#include "sph/geometry/simple_walls.hpp"
#include "sph/numerics/preset.hpp"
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

const Node* section_node(SceneSection section, const Node& fluid, const Node& numerics, const std::optional<Node>& guard) {
  switch (section) {
    case SceneSection::fluid: return &fluid;
    case SceneSection::numerics: return &numerics;
    case SceneSection::guard: return guard ? &*guard : nullptr;
    case SceneSection::none: break;
  }
  return nullptr;
}

// Every parameter a scene takes, by key: the command line's, else the scene file's, else the preset's, else the
// declared default. A key the scene must give is read from the file whatever the others say.
ParameterValues scene_parameters(const Node& fluid, const Node& numerics, const std::optional<Node>& guard,
                                 const std::string& preset_name, const ParameterValues& given) {
  const ParameterValues preset = preset_name.empty() ? ParameterValues{} : load_numerics_preset(preset_name).values;
  ParameterValues values;
  for (const auto& g : parameter_groups())
    for (const auto& p : g.parameters) {
      const Node* node = section_node(p.section, fluid, numerics, guard);
      if (p.section == SceneSection::none) continue;
      double v = p.default_value;
      if (const auto it = preset.find(p.key); it != preset.end()) v = it->second;
      if (node && (p.required_in_scene || node->has(p.key))) v = p.read(*node);
      if (const auto it = given.find(p.key); it != given.end()) v = it->second;
      values[p.key] = v;
    }
  return values;
}

// The largest speed of the scene's walls at their points nearest the box's centre: a plane's speed, a cylinder's
// |omega| r [m/s].
double fastest_wall_speed(const geometry::WallSet& walls, const Box& box) {
  double fastest = 0.0;
  const Vec3 centre = 0.5 * (box.lo + box.hi);
  for (const auto& w : walls) fastest = std::max(fastest, w->sample(centre, 0.0).velocity.stableNorm());
  return fastest;
}

// The fluid, numerics and guard objects: every numerical parameter, the preset's where the file leaves it open, into
// the setup.
struct SceneParameters {
  Node numerics;
  std::string preset;  // empty: none
  ParameterValues values;
};

SceneParameters read_parameters(const Node& root, const SceneOverrides& overrides, Setup& s) {
  const Node fl = root.object("fluid");
  const Node nm = root.object("numerics");
  const auto guard = root.object_if("guard");
  const std::string preset_name = !overrides.preset.empty() ? overrides.preset : nm.string_or("preset", "");
  if (!overrides.preset.empty()) nm.allow("preset");
  ParameterValues values = scene_parameters(fl, nm, guard, preset_name, overrides.values);
  for (const auto& [key, v] : values)
    if (const auto& p = parameter(key); p.to_setup) p.to_setup(s, v);
  if (s.fluid.background_pressure < 0.0)
    fl.fail("background_pressure_Pa", "expected a value >= 0 (a value < 0 asks for Bauer 2016 Table 3.2's, which only "
                                      "an element run has)");
  fl.done();
  nm.done();
  if (guard) guard->done();
  return {nm, preset_name, std::move(values)};
}

void read_box(const Node& root, Box& box) {
  const Node bx = root.object("box");
  box.lo = vec3(bx, "lo_mm", kMm);
  box.hi = vec3(bx, "hi_mm", kMm);
  for (int a = 0; a < 3; ++a)
    if (!(box.hi[a] > box.lo[a])) bx.fail("hi_mm", fmt::format("expected hi > lo on axis {}", "xyz"[a]));
  const std::string periodic = bx.string_or("periodic_axes", "");
  for (char c : periodic) {
    if (c < 'x' || c > 'z') bx.fail("periodic_axes", "expected a string of the letters x, y, z");
    box.periodic[c - 'x'] = true;
  }
  bx.done();
}

// Shifting given as a multiple of the fastest wall's speed.
void set_shifting_speed(const SceneParameters& p, Setup& s) {
  const double over = p.values.at("shifting_over_tip_speed");
  if (!(over > 0.0)) return;
  if (p.numerics.has("shifting_speed_m_s"))
    p.numerics.fail("shifting_over_tip_speed", "expected shifting_over_tip_speed or shifting_speed_m_s, not both");
  const double fastest = fastest_wall_speed(s.walls, s.box);
  if (!(fastest > 0.0))
    p.numerics.fail("shifting_over_tip_speed",
                    fmt::format("{}: expected a moving wall to take the shifting speed from; no wall moves, so give "
                                "shifting_speed_m_s",
                                p.preset.empty() ? "shifting" : "preset " + p.preset));
  s.numerics.shifting_speed = over * fastest;
}

// Tracer slabs along one axis (none: axis < 0).
struct SceneTracers {
  int axis = -1, slabs = 1;
};

SceneTracers read_tracers(const Node& root) {
  SceneTracers t;
  if (const auto tr = root.object_if("tracers")) {
    t.axis = tr->choice("axis", {"x", "y", "z"})[0] - 'x';
    t.slabs = static_cast<int>(tr->integer("slabs", 1, 1000));
    tr->done();
  }
  return t;
}

void read_duration_and_output(const Node& root, Scene& sc) {
  sc.duration = root.number("duration_s", Range::positive());
  const Node out = root.object("output");
  sc.output.interval = out.number("interval_s", Range::positive());
  sc.output.vtk = out.boolean_or("vtk", false);
  sc.output.vtk_interval = out.number_or("vtk_interval_s", sc.output.interval, Range::positive());
  sc.output.checkpoint_interval = out.number_or("checkpoint_interval_s", 0.0, Range::non_negative());
  out.done();
}

// The particles: a lattice at dx on the walls' fluid side, `min_distance` [m] or more from them.
void fill_scene(const Node& root, double min_distance, const SceneTracers& tracers, Setup& s) {
  try {
    s.particles = fill_lattice(s.box, s.numerics.dx, fluid_side_of(s.walls, min_distance));
  } catch (const InputError& e) {
    root.fail_here(e.what());  // the lattice's limits concern the box and dx together: the file names both
  }
  if (s.particles.size() == 0) root.fail("box", "expected a fluid domain that holds particles; the lattice found none");
  if (tracers.axis >= 0) label_slabs(s.particles, s.box, tracers.axis, tracers.slabs);
}

// The file as read, with what it resolved to in SI units and every parameter's value.
nlohmann::json resolved_scene(const Node& root, const Setup& s, const SceneParameters& p) {
  nlohmann::json resolved = root.raw();
  resolved["resolved_SI"] = {{"dx_m", s.numerics.dx},
                             {"h_m", s.numerics.dx * s.numerics.h_over_dx},
                             {"particles", s.particles.size()},
                             {"body_force_m_s2", {s.body_force.x(), s.body_force.y(), s.body_force.z()}},
                             {"shifting_speed_m_s", s.numerics.shifting_speed}};
  if (!p.preset.empty()) resolved["resolved_SI"]["numerics_preset"] = p.preset;
  resolved["parameters"] = nlohmann::json::object();
  for (const auto& [key, v] : p.values) resolved["parameters"][key] = parameter(key).value_json(v);
  return resolved;
}

}  // namespace

Scene load_scene(const std::filesystem::path& path, const SceneOverrides& overrides) {
  const Node root = config::load(path);
  root.allow("note");
  Scene sc;
  sc.file = path.string();
  Setup& s = sc.setup;
  const SceneParameters parameters = read_parameters(root, overrides, s);
  read_box(root, s.box);
  for (const auto& w : root.objects("walls")) s.walls.push_back(load_wall(w, s.guard.max_mach * s.fluid.sound_speed));
  s.body_force = vec3_or(root, "body_force_m_s2", 1.0);
  set_shifting_speed(parameters, s);

  double min_distance = 0.0;
  if (const auto f = root.object_if("fill")) {
    min_distance = f->number_or("min_wall_distance_over_dx", 0.0, Range::closed(0.0, 2.0)) * s.numerics.dx;
    f->done();
  }
  const SceneTracers tracers = read_tracers(root);
  read_duration_and_output(root, sc);
  root.done();

  fill_scene(root, min_distance, tracers, s);
  sc.resolved = resolved_scene(root, s, parameters);
  return sc;
}

}  // namespace tsesim::sph
