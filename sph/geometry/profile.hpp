#pragma once
// The self-wiping (Erdmenger) profile of a screw with z = 1, 2 or 3 flights, in its own body frame (axis at
// the origin, the middle of a tip on the +x axis). The ideal profile (two of them touch as they co-rotate at
// centerline distance a) is built from arcs: tip (radius Ra about the axis), flank (radius a about a point of
// the tip circle) and root (radius a − Ra). Clearances come from eroding it by `erosion`: every arc moves
// inwards by that amount (same centres), and the tip and flank arcs meet at a new, exactly computed corner.
// All queries are closed forms over those arcs, so distances are exact Euclidean ones.
#include <string>
#include <vector>

#include "common/errors.hpp"
#include "sph/geometry/arc.hpp"

namespace tsesim::geometry {

// An impossible geometry. `quantity` names the input to change: "flights", "centerline_distance",
// "screw_outer_diameter" or "clearance".
class GeometryError : public InputError {
 public:
  GeometryError(std::string quantity, const std::string& message)
      : InputError(message), quantity_(std::move(quantity)) {}
  const std::string& quantity() const { return quantity_; }

 private:
  std::string quantity_;
};

struct ProfileParams {
  int flights;                 // z
  double centerline_distance;  // a [m]
  double ideal_tip_radius;     // Ra of the touching profile [m]
  double erosion;              // inward offset [m]; half the screw–screw clearance for a conveying element
};

class ScrewProfile {
 public:
  // Throws GeometryError when no such profile exists (tip angle ≤ 0, screws that do not intermesh, an
  // erosion that eats the root or the tip).
  explicit ScrewProfile(const ProfileParams& p);

  struct Hit {
    double distance;  // signed: > 0 outside the solid
    Vec2 point;       // nearest point of the outline
    Vec2 normal;      // unit, pointing out of the solid (the gradient of `distance`)
  };
  Hit nearest(const Vec2& q) const;
  bool contains(const Vec2& q) const { return q.norm() < radius_at(std::atan2(q.y(), q.x())); }
  // Polar radius of the (eroded) outline at body angle theta; the profile is star-shaped about its axis.
  double radius_at(double theta) const;

  const ProfileParams& params() const { return p_; }
  int flights() const { return p_.flights; }
  double tip_radius() const { return tip_.radius; }
  double root_radius() const { return root_.radius; }
  double tip_angle() const { return alpha_; }  // α = π/z − 2ψ of the ideal profile [rad]
  // Area enclosed by the outline, by Green's theorem over its arcs (closed form).
  double area() const;
  // Area of the ideal profile by the textbook formula z[ψa² − a Ra sin ψ + (α/2)(Ra² + Ri²)].
  double ideal_area() const;
  // The closed outline, counter-clockwise, every arc end included; about `per_wedge` points per half flight.
  std::vector<Vec2> outline(int per_wedge) const;

 private:
  // Maps q into the wedge 0 ≤ θ ≤ π/z by the profile's symmetries; `unfold` maps wedge vectors back.
  struct Fold {
    Vec2 q;
    double t;       // polar angle of q in the wedge
    double c, s;    // cosine and sine of the sector rotation
    double mirror;  // −1 where the wedge is the mirror image
    Vec2 unfold(const Vec2& v) const {
      const double y = mirror * v.y();
      return {c * v.x() - s * y, s * v.x() + c * y};
    }
  };
  Fold fold(const Vec2& q) const;
  double radius_in_wedge(double t) const;

  ProfileParams p_;
  double alpha_, beta_, wedge_;
  // Cosines and sines of the sector rotations m·2π/z, m = −2..2 (no trigonometry per query for them).
  double sector_cos_[5], sector_sin_[5];
  Arc tip_, flank_, root_;
};

}  // namespace tsesim::geometry
