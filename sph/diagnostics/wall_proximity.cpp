#include "sph/diagnostics/wall_proximity.hpp"

#include <algorithm>
#include <limits>
#include <random>

namespace tsesim::diag {

WallProximityCensus wall_proximity_census(const sph::Particles& p, const geometry::WallSet& walls, double t,
                                          double reach, double spacing) {
  WallProximityCensus c;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const geometry::Vec3 x(p.x[i], p.y[i], p.z[i]);
    double first = std::numeric_limits<double>::infinity(), second = first;
    for (const auto& w : walls) {
      const double d = w->sample(x, t).distance;
      if (d < first) {
        second = first;
        first = d;
      } else if (d < second) {
        second = d;
      }
    }
    if (first < 0.25 * spacing) ++c.within_quarter_spacing;
    if (first < 0.5 * spacing) ++c.within_half_spacing;
    if (second >= reach) continue;
    ++c.in_clearances;
    c.mean_clearance += first + second;
  }
  if (c.in_clearances > 0) c.mean_clearance /= static_cast<double>(c.in_clearances);
  return c;
}

double near_wall_volume(const geometry::WallSet& walls, const sph::Box& box, double t, double thickness,
                        std::size_t samples) {
  std::mt19937_64 rng(20261214);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Eigen::Vector3d len = box.length();
  std::size_t hits = 0;
  for (std::size_t k = 0; k < samples; ++k) {
    const geometry::Vec3 x = box.lo + Eigen::Vector3d(u(rng), u(rng), u(rng)).cwiseProduct(len);
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& w : walls) nearest = std::min(nearest, w->sample(x, t).distance);
    if (nearest > 0.0 && nearest < thickness) ++hits;
  }
  return static_cast<double>(hits) / static_cast<double>(samples) * len.prod();
}

}  // namespace tsesim::diag
