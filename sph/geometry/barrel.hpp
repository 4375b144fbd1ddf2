#pragma once
// The figure-eight barrel: fluid inside the union of two bores of diameter D about (0,0) and (a,0). Its
// boundary is two arcs that meet at the cusps (a/2, ±sqrt(D²/4 − a²/4)); distances are exact closed forms.
#include <vector>

#include "sph/geometry/arc.hpp"
#include "sph/geometry/wall.hpp"

namespace tsesim::geometry {

class FigureEightBore {
 public:
  // Throws GeometryError unless 0 < a < D.
  FigureEightBore(double bore_diameter, double centerline_distance);

  struct Hit {
    double distance;  // signed: > 0 in the fluid
    Vec2 point;
    Vec2 normal;  // unit, into the fluid
  };
  Hit nearest(const Vec2& q) const;
  bool contains(const Vec2& q) const {
    const double R2 = radius() * radius();
    return q.squaredNorm() < R2 || (q - Vec2(a_, 0.0)).squaredNorm() < R2;
  }
  double radius() const { return left_.radius; }
  // ½[(π − ψb) D² + a sqrt(D² − a²)] with ψb = arccos(a/D).
  double area() const;
  std::vector<Vec2> outline(int points) const;

 private:
  double a_;
  Arc left_, right_;
};

// The barrel as a fixed, axially uniform wall (exact everywhere).
class BarrelWall final : public Wall {
 public:
  explicit BarrelWall(FigureEightBore bore) : bore_(std::move(bore)) {}
  std::string name() const override { return "barrel"; }
  WallSample sample(const Vec3& x, double t) const override;
  double accurate_within() const override;
  double max_surface_speed() const override { return 0.0; }
  const FigureEightBore& bore() const { return bore_; }

 private:
  FigureEightBore bore_;
};

}  // namespace tsesim::geometry
