#pragma once
// Circular arcs, the only curves of a self-wiping profile and of the figure-eight bore, and the exact
// Euclidean distance from a point to one of them. Header-only: it sits on the per-particle path.
#include <cmath>
#include <numbers>

#include <Eigen/Core>

namespace tsesim::geometry {

using Vec2 = Eigen::Vector2d;

inline Vec2 unit_at(double angle) { return {std::cos(angle), std::sin(angle)}; }

// Rotates v by `angle` counter-clockwise.
inline Vec2 rotated(const Vec2& v, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// The points centre + radius·(cos φ, sin φ) for φ from `start` counter-clockwise through `span` (0..2π).
struct Arc {
  Arc() = default;
  Arc(Vec2 c, double r, double from, double through)
      : centre(c), radius(r), start(from), span(through), first(unit_at(from)), last(unit_at(from + through)) {}
  Vec2 centre = Vec2::Zero();
  double radius = 0.0;
  double start = 0.0;
  double span = 0.0;
  Vec2 first = Vec2::UnitX(), last = Vec2::UnitX();  // unit radials at the two ends
  Vec2 point_at(double u) const { return centre + radius * unit_at(start + u); }
  // Whether the direction v (from the centre) lies within the arc's angular range.
  bool covers(const Vec2& v) const {
    if (span <= std::numbers::pi) return cross(first, v) >= 0.0 && cross(v, last) >= 0.0;
    return !(cross(last, v) > 0.0 && cross(v, first) > 0.0);
  }
};

struct ArcHit {
  double distance;  // unsigned, to the nearest point of the arc
  Vec2 point;       // that nearest point
  Vec2 radial;      // unit vector from the centre through `point`
};

inline ArcHit nearest_on_arc(const Arc& arc, const Vec2& q) {
  const Vec2 v = q - arc.centre;
  const double len = v.norm();
  if (len > 0.0 && arc.covers(v)) {
    const Vec2 radial = v / len;
    return {std::abs(len - arc.radius), arc.centre + arc.radius * radial, radial};
  }
  // Outside the angular range the nearest point is one of the two ends.
  const Vec2 p0 = arc.centre + arc.radius * arc.first, p1 = arc.centre + arc.radius * arc.last;
  const double d0 = (q - p0).norm(), d1 = (q - p1).norm();
  return d0 <= d1 ? ArcHit{d0, p0, arc.first} : ArcHit{d1, p1, arc.last};
}

}  // namespace tsesim::geometry
