#include "sph/geometry/kneading_screw.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tsesim::geometry {

bool KneadingScrewWall::solid_contains(const Vec3& x, double t) const {
  return profile_->contains(rotated(relative(x), -section_angle(x.z(), t)));
}

WallSample KneadingScrewWall::sample(const Vec3& x, double t) const {
  const Vec2 q = relative(x);
  const double z = x.z();
  // Discs farther than accurate_within() along the axis cannot be nearer than that.
  const long k_lo = static_cast<long>(std::floor((z - accurate_) / width_));
  const long k_hi = static_cast<long>(std::floor((z + accurate_) / width_));
  double best = std::numeric_limits<double>::infinity();
  Vec3 best_n = Vec3::UnitZ();
  for (long k = k_lo; k <= k_hi; ++k) {
    const double angle = motion_.phase + motion_.omega_z * t + stagger_ * static_cast<double>(k);
    const auto h = profile_->nearest(rotated(q, -angle));
    const Vec2 n2 = rotated(h.normal, angle);
    const Vec3 radial(n2.x(), n2.y(), 0.0);
    const double centre = (static_cast<double>(k) + 0.5) * width_;
    const Vec3 axial(0.0, 0.0, z >= centre ? 1.0 : -1.0);
    const double dax = std::abs(z - centre) - 0.5 * width_;
    double d;
    Vec3 n;
    if (h.distance < 0.0 && dax < 0.0) {
      d = std::max(h.distance, dax);
      n = h.distance > dax ? radial : axial;
    } else {
      const double dr = std::max(h.distance, 0.0), dz = std::max(dax, 0.0);
      d = std::hypot(dr, dz);
      n = d > 0.0 ? Vec3((dr * radial + dz * axial) / d) : (h.distance >= dax ? radial : axial);
    }
    if (d < best) best = d, best_n = n;
  }
  const double gap = std::min(z - static_cast<double>(k_lo) * width_, static_cast<double>(k_hi + 1) * width_ - z);
  best = std::min(best, gap);
  return {best, best_n, velocity_at(x - best * best_n)};
}

}  // namespace tsesim::geometry
