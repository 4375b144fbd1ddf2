#include "sph/scene/validation.hpp"

#include "sph/scene/gap_validation.hpp"
#include "sph/scene/validation_support.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <memory>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "common/errors.hpp"
#include "sph/geometry/simple_walls.hpp"
#include "sph/scene/lattice.hpp"
#include "sph/scene/particle_packing.hpp"
#include "sph/solver/simulation.hpp"

namespace tsesim::sph {

namespace {

using geometry::CylinderWall;
using geometry::PlaneWall;
using namespace validation;

// Relative L2 error of a velocity component over all particles against its exact value there, reported as
// rms values so that measured and exact read as velocities; rel_error is ||u - u_exact|| / ||u_exact||.
// `component(p, i)` returns {measured, exact} for particle i.
using Component = std::function<std::pair<double, double>(const Particles&, std::size_t)>;

ValidationResult profile_result(std::string name, std::string quantity, const Simulation& sim,
                                const Component& component, const RunStats& st) {
  const auto& p = sim.particles();
  double e2 = 0, u2 = 0, m2 = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto [u, ue] = component(p, i);
    e2 += (u - ue) * (u - ue);
    u2 += ue * ue;
    m2 += u * u;
  }
  const double n = static_cast<double>(p.size());
  auto r = result(std::move(name), std::move(quantity), std::sqrt(m2 / n), std::sqrt(u2 / n), st);
  r.rel_error = std::sqrt(e2 / u2);
  return r;
}

Component channel_profile(std::function<double(double)> exact) {
  return [exact](const Particles& p, std::size_t i) { return std::pair{p.vx[i], exact(p.y[i])}; };
}

// A channel between y = 0 and y = W, periodic in x and z.
Setup channel(const ValidationOptions& opt, double W, geometry::Vec3 top_velocity) {
  Setup s = base_setup(opt);
  s.box.lo = {0, 0, 0};
  s.box.hi = {kThinLayers * kDx, W, kThinLayers * kDx};
  s.box.periodic = {true, false, true};
  s.walls = {std::make_shared<PlaneWall>("bottom", geometry::Vec3(0, 0, 0), geometry::Vec3(0, 1, 0)),
             std::make_shared<PlaneWall>("top", geometry::Vec3(0, W, 0), geometry::Vec3(0, -1, 0), top_velocity)};
  s.particles = fill_lattice(s.box, kDx, fluid_side_of(s.walls));
  return s;
}

std::vector<ValidationResult> poiseuille(const ValidationOptions& opt) {
  const double W = opt.resolution * kDx;
  const double f = 8.0 * kNu * kURef / (W * W);  // centre-line velocity u_ref
  Setup s = channel(opt, W, geometry::Vec3::Zero());
  s.body_force = {f, 0, 0};
  Simulation sim(std::move(s));
  const auto st = run_and_average(sim, opt.viscous_times, W * W / kNu,
                                  [](const Simulation& m) { return m.mean_velocity().x(); });
  const auto exact = [&](double y) { return f * y * (W - y) / (2.0 * kNu); };
  return {result("poiseuille_mean", "mean velocity u_x [m/s]", st.mean, f * W * W / (12.0 * kNu), st),
          profile_result("poiseuille_profile", "rms u_x over the particles [m/s]", sim, channel_profile(exact), st)};
}

std::vector<ValidationResult> couette(const ValidationOptions& opt) {
  const double W = opt.resolution * kDx, U = kURef;
  Setup s = channel(opt, W, geometry::Vec3(U, 0, 0));
  const double area = s.box.length().x() * s.box.length().z();
  Simulation sim(std::move(s));
  // The moving wall is dragged back by the fluid: shear stress eta U / W.
  const auto st = run_and_average(sim, opt.viscous_times, W * W / kNu,
                                  [area](const Simulation& m) { return -m.wall_force(1).x() / area; });
  const auto exact = [&](double y) { return U * y / W; };
  return {result("couette_shear", "shear stress on the moving wall [Pa]", st.mean, kEta * U / W, st),
          profile_result("couette_profile", "rms u_x over the particles [m/s]", sim, channel_profile(exact), st)};
}

// Two coaxial cylinders about the z axis, gap = resolution dx, R2 = 2 R1, periodic in z.
Setup annulus_setup(const ValidationOptions& opt, double R1, double R2, double omega) {
  Setup s = base_setup(opt);
  const double L = kThinLayers * kDx;
  s.box.lo = {-R2, -R2, 0};
  s.box.hi = {R2, R2, L};
  s.box.periodic = {false, false, true};
  const geometry::Vec3 o(0, 0, 0), ez(0, 0, 1);
  const auto walls = [&](double w) -> geometry::WallSet {
    return {std::make_shared<CylinderWall>("inner", o, ez, R1, true, w),
            std::make_shared<CylinderWall>("outer", o, ez, R2, false)};
  };
  s.walls = walls(omega);
  if (!opt.packed_lattice_start) {
    s.particles = fill_rings(R1, R2, 0.0, L, kDx);
    return s;
  }
  s.particles = fill_lattice(s.box, kDx, fluid_side_of(s.walls, opt.lattice_min_wall_distance_over_dx * kDx));
  // With p_bg as in the element scenes (Table 3.2's 1400 Pa against ρc² = 4e5 Pa): packed particles sit closer to
  // the walls than rings, and without a background pressure a slight expansion pulls them into the wall.
  s.fluid.background_pressure = opt.background_pressure_over_rho_c2 * kRho * opt.sound_speed * opt.sound_speed;
  Setup still = s;
  still.walls = walls(0.0);
  // The element scenes pack at 2000 Pa with ρc² = 4e5 Pa; the same ratio keeps the packing as gentle here.
  s.particles = pack_particles(std::move(still), {1000, 0.005 * kRho * opt.sound_speed * opt.sound_speed, 0.95});
  if (opt.hold_volume) hold_lattice_volume(s, kPi * (R2 * R2 - R1 * R1) * L);
  return s;
}

std::vector<ValidationResult> taylor_couette(const ValidationOptions& opt) {
  const double gap = opt.resolution * kDx, R1 = gap, R2 = 2.0 * gap;
  const double omega = kURef / R1;
  Setup s = annulus_setup(opt, R1, R2, omega);
  const double L = s.box.length().z();
  Simulation sim(std::move(s));
  const auto st = run_and_average(sim, opt.viscous_times, gap * gap / kNu,
                                  [L](const Simulation& m) { return -m.wall_torque(0) / L; });
  const double d2 = R2 * R2 - R1 * R1;
  const double exact = 4.0 * kPi * kEta * omega * R1 * R1 * R2 * R2 / d2;
  const double A = -omega * R1 * R1 / d2, B = omega * R1 * R1 * R2 * R2 / d2;
  const Component u_theta = [A, B](const Particles& p, std::size_t i) {
    const double r = std::hypot(p.x[i], p.y[i]);
    return std::pair{(p.x[i] * p.vy[i] - p.y[i] * p.vx[i]) / r, A * r + B / r};
  };
  return {result("taylor_couette_torque", "torque per length on the inner cylinder [N m/m]", st.mean, exact, st),
          profile_result("taylor_couette_profile", "rms u_theta over the particles [m/s]", sim, u_theta, st)};
}

std::vector<ValidationResult> annulus(const ValidationOptions& opt) {
  const double gap = opt.resolution * kDx, R1 = gap, R2 = 2.0 * gap;
  // Body force for a peak velocity of about u_ref (the plane-channel value for the gap).
  const double f = 8.0 * kNu * kURef / (gap * gap);
  Setup s = annulus_setup(opt, R1, R2, 0.0);
  s.body_force = {0, 0, f};
  Simulation sim(std::move(s));
  const double area = kPi * (R2 * R2 - R1 * R1);
  const auto st = run_and_average(sim, opt.viscous_times, gap * gap / kNu,
                                  [area](const Simulation& m) { return m.mean_velocity().z() * area; });
  const double d2 = R2 * R2 - R1 * R1;
  const double exact = kPi * f / (8.0 * kNu) * (R2 * R2 * R2 * R2 - R1 * R1 * R1 * R1 - d2 * d2 / std::log(R2 / R1));
  return {result("annulus_throughput", "volume flow A_free mean(v_z) [m3/s]", st.mean, exact, st)};
}

}  // namespace

const std::vector<std::string>& validation_cases() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n{"poiseuille", "couette", "taylor_couette", "annulus"};
    n.insert(n.end(), gap_validation_cases().begin(), gap_validation_cases().end());
    n.push_back("gap");
    return n;
  }();
  return names;
}

std::vector<ValidationResult> run_validation(const std::string& name, const ValidationOptions& opt) {
  if (opt.resolution < 8) throw InputError(fmt::format("resolution: expected at least 8 particles across, got {}", opt.resolution));
  if (!(opt.viscous_times > 0.0)) throw InputError("viscous times: expected a positive number");
  if (name == "poiseuille") return poiseuille(opt);
  if (name == "couette") return couette(opt);
  if (name == "taylor_couette") return taylor_couette(opt);
  if (name == "annulus") return annulus(opt);
  if (name == "gap") return gap_validation_sweep(opt);
  const auto& gaps = gap_validation_cases();
  if (std::find(gaps.begin(), gaps.end(), name) != gaps.end()) return run_gap_validation(name, opt);
  throw InputError(fmt::format("validation case: expected one of {}; got \"{}\"", fmt::join(validation_cases(), ", "),
                               name));
}

}  // namespace tsesim::sph
