#include "sph/diagnostics/segregation.hpp"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "common/errors.hpp"

namespace tsesim::diag {
namespace {

struct Grid {
  std::size_t nx, ny, nz;
  std::size_t size() const { return nx * ny * nz; }
};

Grid make_grid(const BoxLattice& l) {
  if (!(l.box_m > 0.0)) throw InputError(fmt::format("sample box size must be positive, got {} m", l.box_m));
  const Eigen::Vector3d extent = l.hi - l.lo;
  auto along = [&](double e) { return e > 0.0 ? static_cast<std::size_t>(std::floor(e / l.box_m)) : 0; };
  Grid g{along(extent.x()), along(extent.y()), along(extent.z())};
  if (g.size() == 0) throw InputError(fmt::format("no whole {} m sample box fits the bounding box", l.box_m));
  return g;
}

}  // namespace

BoxLattice anchored_lattice(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double box_m,
                            const Eigen::Vector3d& anchor) {
  if (!(box_m > 0.0)) throw InputError(fmt::format("sample box size must be positive, got {} m", box_m));
  Eigen::Vector3d start;
  // The small slack keeps a face that lies on lo (to rounding) from adding a slab of boxes below it.
  for (int k = 0; k < 3; ++k) start[k] = anchor[k] - box_m * std::ceil((anchor[k] - lo[k]) / box_m - 1e-9);
  return {start, hi, box_m};
}

BoxRule box_rule_for_spacing(double box_m, double spacing_m, double tolerance) {
  if (!(box_m > 0.0) || !(spacing_m > 0.0))
    throw InputError(fmt::format("box size ({} m) and particle spacing ({} m) must be positive", box_m, spacing_m));
  const double r = box_m / spacing_m;
  return {r * r * r, tolerance};
}

std::string describe(const BoxRule& rule, double box_m) {
  return fmt::format(
      "cubic boxes of {:.3g} mm; a box is used when no wall cuts it and it holds {:.1f} +- {:.1f} particles; "
      "empty, cut and off-count boxes are rejected",
      box_m * 1e3, rule.expected_count, rule.tolerance);
}

Segregation segregation(std::span<const double> x, std::span<const double> y, std::span<const double> z,
                        std::span<const std::uint8_t> labels, int species, const BoxLattice& lattice,
                        const BoxRule& rule, const BoxCutTest& cut) {
  const std::size_t n = x.size();
  if (y.size() != n || z.size() != n || labels.size() != n)
    throw InputError("segregation: positions and labels must have the same length");
  if (species < 2) throw InputError(fmt::format("segregation needs at least two species, got {}", species));
  const Grid g = make_grid(lattice);
  const auto ns = static_cast<std::size_t>(species);

  std::vector<std::uint32_t> counts(g.size() * ns, 0);
  const double inv = 1.0 / lattice.box_m;
  for (std::size_t i = 0; i < n; ++i) {
    if (labels[i] >= ns) throw InputError(fmt::format("segregation: label {} of particle {} >= {}", labels[i], i, ns));
    const double fx = std::floor((x[i] - lattice.lo.x()) * inv);
    const double fy = std::floor((y[i] - lattice.lo.y()) * inv);
    const double fz = std::floor((z[i] - lattice.lo.z()) * inv);
    if (!(fx >= 0.0 && fy >= 0.0 && fz >= 0.0)) continue;  // also drops non-finite positions
    const auto ix = static_cast<std::size_t>(fx), iy = static_cast<std::size_t>(fy), iz = static_cast<std::size_t>(fz);
    if (ix >= g.nx || iy >= g.ny || iz >= g.nz) continue;
    ++counts[((iz * g.ny + iy) * g.nx + ix) * ns + labels[i]];
  }

  Segregation r;
  r.boxes.total = g.size();
  std::vector<std::size_t> accepted;
  std::vector<double> box_count;
  for (std::size_t b = 0; b < g.size(); ++b) {
    double c = 0.0;
    for (std::size_t s = 0; s < ns; ++s) c += counts[b * ns + s];
    if (c == 0.0) {
      ++r.boxes.empty;
      continue;
    }
    if (cut) {
      const std::size_t ix = b % g.nx, iy = (b / g.nx) % g.ny, iz = b / (g.nx * g.ny);
      const Eigen::Vector3d lo = lattice.lo + lattice.box_m * Eigen::Vector3d(ix, iy, iz);
      if (cut(lo, lo + Eigen::Vector3d::Constant(lattice.box_m))) {
        ++r.boxes.cut_by_wall;
        continue;
      }
    }
    if (c < rule.expected_count - rule.tolerance) {
      ++r.boxes.too_few;
      continue;
    }
    if (c > rule.expected_count + rule.tolerance) {
      ++r.boxes.too_many;
      continue;
    }
    accepted.push_back(b);
    box_count.push_back(c);
  }
  r.boxes.accepted = accepted.size();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  r.S_species.assign(ns, nan);
  r.mean_concentration.assign(ns, nan);
  const std::size_t k = accepted.size();
  if (k < 2) {
    r.S = r.S_random = nan;
    return r;
  }
  const double kd = static_cast<double>(k);
  double inv_n = 0.0, total = 0.0;
  for (double c : box_count) {
    inv_n += 1.0 / c;
    total += c;
  }
  r.mean_count = total / kd;
  r.S_random = std::sqrt((kd - 1.0) / kd * inv_n / kd);

  double var_sum = 0.0, var0_sum = 0.0;
  for (std::size_t s = 0; s < ns; ++s) {
    double mean = 0.0;
    for (std::size_t j = 0; j < k; ++j) mean += counts[accepted[j] * ns + s] / box_count[j];
    mean /= kd;
    double ss = 0.0;
    for (std::size_t j = 0; j < k; ++j) {
      const double d = counts[accepted[j] * ns + s] / box_count[j] - mean;
      ss += d * d;
    }
    const double var = ss / (kd - 1.0);
    const double var0 = kd / (kd - 1.0) * mean * (1.0 - mean);
    r.mean_concentration[s] = mean;
    if (var0 > 0.0) r.S_species[s] = std::sqrt(var / var0);
    var_sum += var;
    var0_sum += var0;
  }
  r.S = var0_sum > 0.0 ? std::sqrt(var_sum / var0_sum) : nan;
  return r;
}

}  // namespace tsesim::diag
