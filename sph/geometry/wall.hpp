#pragma once
// The one interface through which the SPH solver sees a solid: for a point and a time, the signed distance
// to the wall surface, the unit normal and the wall's velocity there. Walls are queried once per particle
// per step (never per pair), so a virtual call here costs nothing that matters.
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace tsesim::geometry {

using Vec3 = Eigen::Vector3d;

struct WallSample {
  // Signed Euclidean distance to the wall surface [m]: > 0 on the fluid side, < 0 inside the solid.
  double distance;
  // Unit normal at the nearest surface point, pointing into the fluid.
  Vec3 normal;
  // Velocity of the wall material at the nearest surface point [m/s].
  Vec3 velocity;
};

// A rigid wall: fixed, or rotating about an axis at a constant angular speed.
class Wall {
 public:
  virtual ~Wall() = default;
  virtual std::string name() const = 0;
  // `x` in metres, `t` in seconds. Exact (true Euclidean) within `accurate_within()` of the surface;
  // farther away the distance is a lower bound of the true one, still with the right sign.
  virtual WallSample sample(const Vec3& x, double t) const = 0;
  // Distance up to which sample() is exact [m]; callers that need more get an error at set-up.
  virtual double accurate_within() const = 0;
  // The axis that torques are taken about (a point on it and a unit direction).
  virtual Vec3 axis_point() const { return Vec3::Zero(); }
  virtual Vec3 axis_direction() const { return Vec3::UnitZ(); }
  // Angular speed about axis_direction() [rad/s]; 0 for a fixed wall.
  virtual double angular_speed() const { return 0.0; }
};

using WallPtr = std::shared_ptr<const Wall>;
using WallSet = std::vector<WallPtr>;

}  // namespace tsesim::geometry
