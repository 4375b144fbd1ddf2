#include "sph/diagnostics/dimensionless.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "common/errors.hpp"

namespace tsesim::diag {
namespace {

void require_positive(double v, const char* what) {
  if (!(v > 0.0) || !std::isfinite(v)) throw InputError(fmt::format("{} must be positive and finite, got {}", what, v));
}

void check(const Scales& s) {
  require_positive(s.viscosity_Pa_s, "viscosity_Pa_s");
  require_positive(s.speed_rps, "speed (rev/s)");
  require_positive(s.bore_m, "barrel bore D (m)");
  require_positive(s.length_m, "element length L (m)");
}

void require_same_size(std::size_t a, std::size_t b, const char* what) {
  if (a != b) throw std::invalid_argument(fmt::format("{}: array sizes differ ({} vs {})", what, a, b));
}

}  // namespace

double throughput_star(double vdot_m3_s, const Scales& s) {
  check(s);
  return vdot_m3_s / (s.speed_rps * s.bore_m * s.bore_m * s.bore_m);
}

double pressure_star(double dp_Pa, const Scales& s) {
  check(s);
  return dp_Pa * s.bore_m / (s.viscosity_Pa_s * s.speed_rps * s.length_m);
}

double power_star(double power_W, const Scales& s) {
  check(s);
  return power_W / (s.viscosity_Pa_s * s.speed_rps * s.speed_rps * s.length_m * s.bore_m * s.bore_m);
}

double pumping_power_star(double v_star, double dp_star) { return v_star * dp_star; }

double pumping_efficiency(double v_star, double dp_star, double p_star) {
  if (p_star == 0.0) throw InputError("pumping efficiency needs a non-zero power number P*");
  return pumping_power_star(v_star, dp_star) / p_star;
}

double throughput(std::span<const double> vz, double free_area_m2, std::span<const double> volumes) {
  require_positive(free_area_m2, "free cross-section A_free (m^2)");
  if (vz.empty()) throw InputError("throughput needs at least one fluid particle");
  double sum = 0.0, weight = 0.0;
  if (volumes.empty()) {
    for (double v : vz) sum += v;
    weight = static_cast<double>(vz.size());
  } else {
    require_same_size(vz.size(), volumes.size(), "throughput");
    for (std::size_t i = 0; i < vz.size(); ++i) {
      sum += volumes[i] * vz[i];
      weight += volumes[i];
    }
    require_positive(weight, "total particle volume (m^3)");
  }
  return free_area_m2 * sum / weight;
}

double pressure_rise(double length_m, double density_kg_m3, double opposing_force_N_kg) {
  require_positive(length_m, "element length L (m)");
  require_positive(density_kg_m3, "density (kg/m^3)");
  return length_m * density_kg_m3 * opposing_force_N_kg;
}

double screw_power(double speed_rps, double torque1_N_m, double torque2_N_m) {
  return 2.0 * std::numbers::pi * speed_rps * (torque1_N_m + torque2_N_m);
}

double axial_torque(std::span<const double> x, std::span<const double> y, std::span<const double> z,
                    std::span<const double> fx, std::span<const double> fy, std::span<const double> fz,
                    const Axis& axis) {
  const std::size_t n = x.size();
  for (std::size_t m : {y.size(), z.size(), fx.size(), fy.size(), fz.size()}) require_same_size(n, m, "axial_torque");
  const double len = axis.direction.norm();
  if (!(len > 0.0)) throw InputError("torque axis needs a non-zero direction");
  const Eigen::Vector3d e = axis.direction / len;
  const Eigen::Vector3d p = axis.point;
  // (r × F)·e summed; written out so the loop stays over plain arrays.
  double m = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double rx = x[i] - p.x(), ry = y[i] - p.y(), rz = z[i] - p.z();
    m += e.x() * (ry * fz[i] - rz * fy[i]) + e.y() * (rz * fx[i] - rx * fz[i]) + e.z() * (rx * fy[i] - ry * fx[i]);
  }
  return m;
}

}  // namespace tsesim::diag
