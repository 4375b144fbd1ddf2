#include "sph/geometry/barrel.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

#include "sph/geometry/profile.hpp"

namespace tsesim::geometry {

namespace {
constexpr double pi = std::numbers::pi;
}

FigureEightBore::FigureEightBore(double D, double a) : a_(a) {
  if (!(a > 0.0) || !(a < D))
    throw GeometryError("centerline_distance",
                        fmt::format("centerline distance {:.4g} mm must lie strictly between 0 and the barrel bore "
                                    "{:.4g} mm",
                                    a * 1e3, D * 1e3));
  const double R = D / 2.0;
  const double cusp = std::atan2(std::sqrt(R * R - a * a / 4.0), a / 2.0);  // cusp angle seen from (0,0)
  left_ = Arc{Vec2::Zero(), R, cusp, 2.0 * (pi - cusp)};
  right_ = Arc{Vec2(a, 0.0), R, cusp - pi, 2.0 * (pi - cusp)};
}

FigureEightBore::Hit FigureEightBore::nearest(const Vec2& q) const {
  const ArcHit l = nearest_on_arc(left_, q), r = nearest_on_arc(right_, q);
  const ArcHit& h = l.distance <= r.distance ? l : r;
  const double sign = contains(q) ? 1.0 : -1.0;
  // The fluid lies inside both circles, so on the surface the normal into it is minus the radial direction.
  const Vec2 normal = h.distance > 1e-12 * radius() ? Vec2(sign * (q - h.point).normalized()) : Vec2(-h.radial);
  return {sign * h.distance, h.point, normal};
}

double FigureEightBore::area() const {
  const double D = 2.0 * radius(), psi = std::acos(a_ / D);
  return 0.5 * ((pi - psi) * D * D + a_ * std::sqrt(D * D - a_ * a_));
}

std::vector<Vec2> FigureEightBore::outline(int points) const {
  std::vector<Vec2> out;
  const int half = points / 2;
  for (const Arc* arc : {&right_, &left_})
    for (int j = 0; j < half; ++j) out.push_back(arc->point_at(arc->span * j / half));
  return out;
}

WallSample BarrelWall::sample(const Vec3& x, double) const {
  const auto h = bore_.nearest(Vec2(x.x(), x.y()));
  return {h.distance, Vec3(h.normal.x(), h.normal.y(), 0.0), Vec3::Zero()};
}

double BarrelWall::accurate_within() const { return std::numeric_limits<double>::infinity(); }

}  // namespace tsesim::geometry
