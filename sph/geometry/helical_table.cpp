#include "sph/geometry/helical_table.hpp"

#include <cmath>
#include <numbers>

namespace tsesim::geometry {

HelicalDistanceTable::HelicalDistanceTable(std::shared_ptr<const ScrewProfile> profile, double twist,
                                           double accurate_within, double spacing) {
  sector_ = 2.0 * std::numbers::pi / profile->flights();
  // Two spacings of margin, and an exact reference a few spacings beyond accurate_within, so that every cell the
  // interpolation uses inside the accurate band has exact corners.
  r_lo_ = std::max(0.0, profile->root_radius() - accurate_within - 2.0 * spacing);
  r_hi_ = profile->tip_radius() + accurate_within + 2.0 * spacing;
  nr_ = static_cast<int>(std::ceil((r_hi_ - r_lo_) / spacing)) + 1;
  dr_ = (r_hi_ - r_lo_) / (nr_ - 1);
  npsi_ = static_cast<int>(std::ceil(sector_ * r_hi_ / spacing));
  dpsi_ = sector_ / npsi_;
  const HelicalScrewWall exact("reference", profile, ScrewMotion{Vec2::Zero(), 0.0, 0.0},
                               accurate_within + 4.0 * spacing, twist);
  data_.resize(static_cast<std::size_t>(nr_) * npsi_);
#pragma omp parallel for schedule(dynamic, 4)
  for (int ir = 0; ir < nr_; ++ir) {
    const double r = r_lo_ + ir * dr_;
    for (int j = 0; j < npsi_; ++j) {
      const double psi = j * dpsi_, c = std::cos(psi), s = std::sin(psi);
      // At t = 0 and z = 0 the reference section's body frame is the lab frame.
      const auto w = exact.sample(Vec3(r * c, r * s, 0.0), 0.0);
      data_[static_cast<std::size_t>(ir) * npsi_ + j] = {
          static_cast<float>(w.distance), static_cast<float>(w.normal.x() * c + w.normal.y() * s),
          static_cast<float>(-w.normal.x() * s + w.normal.y() * c), static_cast<float>(w.normal.z())};
    }
  }
}

HelicalDistanceTable::Local HelicalDistanceTable::at(double r, double psi) const {
  const double fr = std::min((r - r_lo_) / dr_, nr_ - 1.000001);
  const int ir = static_cast<int>(fr);
  const double ar = fr - ir;
  double fp = (psi - sector_ * std::floor(psi / sector_)) / dpsi_;
  int j0 = static_cast<int>(fp);
  const double ap = fp - j0;
  if (j0 >= npsi_) j0 -= npsi_;
  const int j1 = j0 + 1 == npsi_ ? 0 : j0 + 1;
  const Local* row0 = &data_[static_cast<std::size_t>(ir) * npsi_];
  const Local* row1 = row0 + npsi_;
  const double w00 = (1 - ar) * (1 - ap), w01 = (1 - ar) * ap, w10 = ar * (1 - ap), w11 = ar * ap;
  const auto mix = [&](float Local::*f) {
    return static_cast<float>(w00 * row0[j0].*f + w01 * row0[j1].*f + w10 * row1[j0].*f + w11 * row1[j1].*f);
  };
  return {mix(&Local::d), mix(&Local::nr), mix(&Local::npsi), mix(&Local::nz)};
}

bool TabulatedHelicalScrewWall::solid_contains(const Vec3& x, double t) const {
  return profile_->contains(rotated(relative(x), -section_angle(x.z(), t)));
}

WallSample TabulatedHelicalScrewWall::sample(const Vec3& x, double t) const {
  const Vec2 q = relative(x);
  const double r = q.norm();
  const Vec2 er = r > 0.0 ? Vec2(q / r) : Vec2::UnitX(), epsi(-er.y(), er.x());
  if (!table_->covers(r)) {
    // Beyond the tip circle or deep inside the root circle: the distance to that circle bounds the true one.
    const double d = r > profile_->tip_radius() ? r - profile_->tip_radius() : r - profile_->root_radius();
    const Vec3 n(er.x(), er.y(), 0.0);
    return {d, n, velocity_at(x - d * n)};
  }
  const auto l = table_->at(r, std::atan2(q.y(), q.x()) - section_angle(x.z(), t));
  const Vec2 n2 = static_cast<double>(l.nr) * er + static_cast<double>(l.npsi) * epsi;
  const Vec3 n = Vec3(n2.x(), n2.y(), l.nz).normalized();
  const double d = l.d;
  return {d, n, velocity_at(x - d * n)};
}

}  // namespace tsesim::geometry
