#pragma once
// What the conveying and the kneading screw walls share: a profile, an axis, a phase, and the rotation.
// Both screws turn the same way at angular speed 2πn. Sense: clockwise seen from +z (Ω_z = −2πn), so that a
// right-handed element conveys towards +z. The Wall interface reports this as axis_direction() = −z with a
// positive angular_speed() = 2πn, so torque about axis_direction() times angular_speed() is the power input.
#include <cmath>
#include <memory>
#include <string>

#include "sph/geometry/profile.hpp"
#include "sph/geometry/wall.hpp"

namespace tsesim::geometry {

struct ScrewMotion {
  Vec2 axis;       // where the screw axis pierces the cross-section [m]
  double phase;    // body angle at t = 0 of the section at z = 0 [rad]
  double omega_z;  // angular velocity about +z [rad/s]
};

class ScrewWall : public Wall {
 public:
  ScrewWall(std::string name, std::shared_ptr<const ScrewProfile> profile, ScrewMotion motion, double accurate_within)
      : name_(std::move(name)), profile_(std::move(profile)), motion_(motion), accurate_(accurate_within) {}

  std::string name() const override { return name_; }
  double accurate_within() const override { return accurate_; }
  Vec3 axis_point() const override { return {motion_.axis.x(), motion_.axis.y(), 0.0}; }
  Vec3 axis_direction() const override { return -Vec3::UnitZ(); }
  double angular_speed() const override { return -motion_.omega_z; }
  double max_surface_speed() const override { return std::abs(motion_.omega_z) * profile_->tip_radius(); }

  // Whether x lies inside the screw at time t (cheap: one 2-D test in x's own cross-section).
  virtual bool solid_contains(const Vec3& x, double t) const = 0;
  // Body angle of the cross-section at height z and time t [rad].
  virtual double section_angle(double z, double t) const = 0;

  const ScrewProfile& profile() const { return *profile_; }
  const ScrewMotion& motion() const { return motion_; }

 protected:
  Vec2 relative(const Vec3& x) const { return {x.x() - motion_.axis.x(), x.y() - motion_.axis.y()}; }
  // Rigid-body velocity of the screw material at p.
  Vec3 velocity_at(const Vec3& p) const {
    return {-motion_.omega_z * (p.y() - motion_.axis.y()), motion_.omega_z * (p.x() - motion_.axis.x()), 0.0};
  }

  std::string name_;
  std::shared_ptr<const ScrewProfile> profile_;
  ScrewMotion motion_;
  double accurate_;
};

}  // namespace tsesim::geometry
