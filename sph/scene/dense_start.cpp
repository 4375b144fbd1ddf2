#include "sph/scene/dense_start.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include <fmt/format.h>

#include "common/errors.hpp"

namespace tsesim::sph {

DenseStart fill_dense_start(const Box& box, const geometry::WallSet& walls, double free_volume, double dx,
                            double density, double density_ratio) {
  if (!(density_ratio >= 1.0))
    throw InputError(fmt::format("initial density ratio: expected at least 1, got {}", density_ratio));
  const auto len = box.length();
  // Across the axis the spacing is free; along the periodic axis it must divide the cell.
  const double s = dx * std::cbrt(1.0 / density_ratio);
  const long nz = std::max(1L, std::lround(len.z() / s));
  const double sz = len.z() / static_cast<double>(nz);
  const long nx = static_cast<long>(std::floor(len.x() / s + 1e-9)), ny = static_cast<long>(std::floor(len.y() / s + 1e-9));
  const auto target = static_cast<std::size_t>(std::llround(free_volume / (dx * dx * dx)));

  std::vector<Eigen::Vector3d> points;
  std::vector<double> clearance;
  for (long k = 0; k < nz; ++k)
    for (long j = 0; j < ny; ++j)
      for (long i = 0; i < nx; ++i) {
        const Eigen::Vector3d x = box.lo + Eigen::Vector3d((i + 0.5) * s, (j + 0.5) * s, (k + 0.5) * sz);
        double d = std::numeric_limits<double>::infinity();
        for (const auto& w : walls) d = std::min(d, w->sample(x, 0.0).distance);
        if (d < 0.25 * s) continue;
        points.push_back(x);
        clearance.push_back(d);
      }
  if (points.size() < target)
    throw InputError(fmt::format("dense start: a lattice at {:.4g} mm holds only {} points a quarter spacing from the walls, "
                                 "{} are needed for dx = {:.4g} mm; raise the initial density ratio (now {:.3g})",
                                 s * 1e3, points.size(), target, dx * 1e3, density_ratio));
  std::vector<std::size_t> order(points.size());
  std::iota(order.begin(), order.end(), 0);
  // The N farthest from the walls; ties broken by index so the start is reproducible.
  std::nth_element(order.begin(), order.begin() + static_cast<long>(target) - 1, order.end(), [&](std::size_t a, std::size_t b) {
    return clearance[a] != clearance[b] ? clearance[a] > clearance[b] : a < b;
  });
  order.resize(target);
  std::sort(order.begin(), order.end());

  DenseStart out;
  out.spacing = s;
  out.wall_distance = std::numeric_limits<double>::infinity();
  out.initial_density = density * free_volume / (static_cast<double>(target) * s * s * sz);
  for (std::size_t idx : order) {
    out.particles.x.push_back(points[idx].x());
    out.particles.y.push_back(points[idx].y());
    out.particles.z.push_back(points[idx].z());
    out.wall_distance = std::min(out.wall_distance, clearance[idx]);
  }
  out.particles.rho.assign(target, out.initial_density);
  out.particles.label.assign(target, 0);
  return out;
}

}  // namespace tsesim::sph
