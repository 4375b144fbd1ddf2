#include "sph/diagnostics/wall_proximity.hpp"

#include <algorithm>
#include <limits>
#include <random>

namespace tsesim::diag {

TwoNearestWalls two_nearest_walls(const geometry::WallSet& walls, const geometry::Vec3& x, double t) {
  TwoNearestWalls n{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  for (const auto& w : walls) {
    const double d = w->sample(x, t).distance;
    if (d < n.first) {
      n.second = n.first;
      n.first = d;
    } else if (d < n.second) {
      n.second = d;
    }
  }
  return n;
}

WallProximityCensus wall_proximity_census(const sph::Particles& p, const geometry::WallSet& walls, double t,
                                          double reach, double spacing) {
  WallProximityCensus c;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const geometry::Vec3 x(p.x[i], p.y[i], p.z[i]);
    const auto [first, second] = two_nearest_walls(walls, x, t);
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
