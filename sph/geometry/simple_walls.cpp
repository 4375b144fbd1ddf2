#include "sph/geometry/simple_walls.hpp"

#include <cmath>
#include <limits>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "common/errors.hpp"

namespace tsesim::geometry {

namespace {
Vec3 unit(const Vec3& v, const std::string& what) {
  const double n = v.norm();
  if (!(n > 0.0) || !std::isfinite(n)) throw InputError(fmt::format("{}: expected a non-zero direction", what));
  return v / n;
}
}  // namespace

PlaneWall::PlaneWall(std::string name, Vec3 point, Vec3 normal, Vec3 velocity)
    : name_(std::move(name)), point_(point), normal_(unit(normal, name_ + " normal")), velocity_(velocity) {}

WallSample PlaneWall::sample(const Vec3& x, double) const {
  return {(x - point_).dot(normal_), normal_, velocity_};
}

double PlaneWall::accurate_within() const { return std::numeric_limits<double>::infinity(); }

CylinderWall::CylinderWall(std::string name, Vec3 axis_point, Vec3 axis_direction, double radius,
                           bool fluid_outside, double angular_speed)
    : name_(std::move(name)),
      point_(axis_point),
      dir_(unit(axis_direction, name_ + " axis")),
      radius_(radius),
      omega_(angular_speed),
      outside_(fluid_outside) {
  if (!(radius > 0.0)) throw InputError(fmt::format("{}: expected a positive radius, got {}", name_, radius));
}

WallSample CylinderWall::sample(const Vec3& x, double) const {
  const Vec3 rel = x - point_;
  const Vec3 radial = rel - rel.dot(dir_) * dir_;
  const double rho = radial.norm();
  // On the axis every direction is nearest; any perpendicular one will do.
  const Vec3 er = rho > 0.0 ? Vec3(radial / rho) : Vec3(dir_.unitOrthogonal());
  const Vec3 wall_velocity = omega_ * radius_ * dir_.cross(er);
  if (outside_) return {rho - radius_, er, wall_velocity};
  return {radius_ - rho, -er, wall_velocity};
}

double CylinderWall::accurate_within() const { return std::numeric_limits<double>::infinity(); }

}  // namespace tsesim::geometry
