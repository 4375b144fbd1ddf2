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

// The points centre + radius·(cos φ, sin φ) for φ from `start` counter-clockwise through `span` (0..2π).
struct Arc {
  Vec2 centre;
  double radius;
  double start;
  double span;
  Vec2 point_at(double u) const { return centre + radius * unit_at(start + u); }
};

struct ArcHit {
  double distance;  // unsigned, to the nearest point of the arc
  Vec2 point;       // that nearest point
  Vec2 radial;      // unit vector from the centre through `point`
};

inline ArcHit nearest_on_arc(const Arc& arc, const Vec2& q) {
  const Vec2 v = q - arc.centre;
  const double len = v.norm();
  double u = std::atan2(v.y(), v.x()) - arc.start;
  u -= 2.0 * std::numbers::pi * std::floor(u / (2.0 * std::numbers::pi));
  if (u <= arc.span) {
    const Vec2 radial = len > 0.0 ? Vec2(v / len) : unit_at(arc.start);
    return {std::abs(len - arc.radius), arc.centre + arc.radius * radial, radial};
  }
  // Outside the angular range the nearest point is one of the two ends.
  const Vec2 r0 = unit_at(arc.start), r1 = unit_at(arc.start + arc.span);
  const Vec2 p0 = arc.centre + arc.radius * r0, p1 = arc.centre + arc.radius * r1;
  const double d0 = (q - p0).norm(), d1 = (q - p1).norm();
  return d0 <= d1 ? ArcHit{d0, p0, r0} : ArcHit{d1, p1, r1};
}

}  // namespace tsesim::geometry
