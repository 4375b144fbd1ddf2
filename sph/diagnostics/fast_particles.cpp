#include "sph/diagnostics/fast_particles.hpp"

#include <cmath>

namespace tsesim::diag {

FastParticleCensus fast_particle_census(const sph::Particles& p, const geometry::WallSet& walls, double t,
                                        double threshold_m_s) {
  FastParticleCensus c;
  const double t2 = threshold_m_s * threshold_m_s;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const geometry::Vec3 v(p.vx[i], p.vy[i], p.vz[i]);
    const double v2 = v.squaredNorm();
    c.max_speed = std::max(c.max_speed, std::sqrt(v2));
    if (v2 <= t2 || walls.empty()) continue;
    const geometry::Vec3 x(p.x[i], p.y[i], p.z[i]);
    auto nearest = walls.front()->sample(x, t);
    for (std::size_t k = 1; k < walls.size(); ++k)
      if (const auto s = walls[k]->sample(x, t); s.distance < nearest.distance) nearest = s;
    const geometry::Vec3 rel = v - nearest.velocity;
    const double vn = rel.dot(nearest.normal);
    ++c.count;
    c.mean_wall_distance += nearest.distance;
    c.mean_normal_speed += std::abs(vn);
    c.mean_tangential_speed += (rel - vn * nearest.normal).norm();
  }
  if (c.count > 0) {
    const double n = static_cast<double>(c.count);
    c.mean_wall_distance /= n;
    c.mean_normal_speed /= n;
    c.mean_tangential_speed /= n;
  }
  return c;
}

}  // namespace tsesim::diag
