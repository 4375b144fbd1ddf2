#pragma once
// A conveying element: the cross-section at height z is the profile turned by `twist`·z (twist = ±2π/T,
// + for a right-handed flight). The 3-D distance to the helical surface is min over dz of
// sqrt(d2(z + dz)² + dz²), d2 being the exact 2-D distance to the section at z + dz (the nearest surface
// point lies in some section). A Lipschitz bound gives a cheap lower bound far from the wall and a bracket
// for the minimisation near it.
#include "sph/geometry/screw_wall.hpp"

namespace tsesim::geometry {

class HelicalScrewWall final : public ScrewWall {
 public:
  HelicalScrewWall(std::string name, std::shared_ptr<const ScrewProfile> profile, ScrewMotion motion,
                   double accurate_within, double twist)
      : ScrewWall(std::move(name), std::move(profile), motion, accurate_within), twist_(twist) {}

  WallSample sample(const Vec3& x, double t) const override;
  bool solid_contains(const Vec3& x, double t) const override;
  double section_angle(double z, double t) const override {
    return motion_.phase + motion_.omega_z * t + twist_ * z;
  }
  double twist() const { return twist_; }

 private:
  double twist_;  // [rad/m]
};

}  // namespace tsesim::geometry
