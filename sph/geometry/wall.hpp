#pragma once
// The one interface through which the SPH solver sees a solid: for a point and a time, the signed distance
// to the wall surface, the unit normal and the wall's velocity there. Walls are queried at most once per
// particle per step (never per pair), so a virtual call here costs nothing that matters.
#include <cmath>
#include <limits>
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

// One piece of the solid next to a point, for the wall terms: the points behind a plane at signed distance a
// along normal_a, or, where the solid has a right-angle edge nearby, behind two perpendicular planes (the
// second at b along normal_b). A plain plane has b = -infinity. Distances and normals as in WallSample.
struct WallPiece {
  double a, b;
  Vec3 normal_a, normal_b;
  Vec3 velocity;  // of the wall material at the piece's nearest point [m/s]

  bool is_plane() const { return b == -std::numeric_limits<double>::infinity(); }
  // Signed distance from the point to the piece and the unit normal there: outside an edge the Euclidean
  // combination of the two plane distances, inside the solid the nearer face.
  struct Nearest {
    double distance;
    Vec3 normal;
  };
  Nearest nearest() const {
    if (is_plane()) return {a, normal_a};
    if (a < 0.0 && b < 0.0) return a > b ? Nearest{a, normal_a} : Nearest{b, normal_b};
    const double da = a > 0.0 ? a : 0.0, db = b > 0.0 ? b : 0.0;
    const double d = std::hypot(da, db);
    if (d == 0.0) return {0.0, a >= b ? normal_a : normal_b};
    return {d, (da * normal_a + db * normal_b) / d};
  }
};
inline constexpr int kMaxWallPieces = 4;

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
  // The fastest the surface moves through space [m/s], so that the distance from a fixed point changes no faster: 0
  // for a surface that slides along itself (a plane moving in its plane, a cylinder turning about its axis). The
  // solver skips the queries of particles that cannot have come within reach since the last one.
  virtual double max_surface_speed() const = 0;
  // Whether the solid has sharp edges that pieces() describes; set-up builds the edge tables only then.
  virtual bool has_edges() const { return false; }
  // The solid within `reach` of x as at most kMaxWallPieces disjoint pieces, written to `out`; returns how
  // many. A smooth wall is the one plane through its nearest point.
  virtual int pieces(const Vec3& x, double t, double reach, WallPiece* out) const {
    const WallSample s = sample(x, t);
    if (s.distance >= reach) return 0;
    out[0] = {s.distance, -std::numeric_limits<double>::infinity(), s.normal, s.normal, s.velocity};
    return 1;
  }
};

using WallPtr = std::shared_ptr<const Wall>;
using WallSet = std::vector<WallPtr>;

}  // namespace tsesim::geometry
