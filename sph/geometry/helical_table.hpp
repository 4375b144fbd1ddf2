#pragma once
// A conveying screw whose distance field is read from a table instead of the helical minimisation.
//
// Why a 2-D table holds the whole 3-D field: the helical body is mapped onto itself by its screw motion (turn by φ,
// shift by φ/twist), and also by a turn of 2π/z, and the wall's own rotation in time is such a turn. So the signed
// distance at any point equals the distance at the point with the same radius r and body angle ψ (the polar angle
// measured in the turning section at the point's height), and the normal's radial, tangential and axial components
// are the same there too. The table stores d, n_r, n_ψ and n_z over r and ψ in one flight's sector (0 ≤ ψ < 2π/z),
// tabulated once from the exact HelicalScrewWall; a query is one atan2 and a bilinear interpolation.
//
// Outside the tabulated ring (root − accurate_within to tip + accurate_within) the distance is a bound by the tip or
// root circle, which is all the Wall contract asks for there. Its accuracy is tested against the exact wall.
#include <memory>
#include <vector>

#include "sph/geometry/helical_screw.hpp"

namespace tsesim::geometry {

class HelicalDistanceTable {
 public:
  // Tabulates the exact distance field of a screw with this profile and twist, exact within `accurate_within`, on
  // a polar grid whose spacing along r and along the arc at the outer radius is at most `spacing` [m].
  HelicalDistanceTable(std::shared_ptr<const ScrewProfile> profile, double twist, double accurate_within,
                       double spacing);

  struct Local {
    float d, nr, npsi, nz;
  };
  // r in the tabulated ring, psi any body angle [rad].
  Local at(double r, double psi) const;
  bool covers(double r) const { return r >= r_lo_ && r <= r_hi_; }
  double spacing() const { return dr_; }
  std::size_t nodes() const { return data_.size(); }

 private:
  double r_lo_, r_hi_, dr_, dpsi_, sector_;
  int nr_, npsi_;
  std::vector<Local> data_;  // [ir * npsi_ + ipsi]
};

class TabulatedHelicalScrewWall final : public ScrewWall {
 public:
  // `table` must be tabulated for this wall's profile and twist; both screws of an element share one.
  TabulatedHelicalScrewWall(std::string name, std::shared_ptr<const ScrewProfile> profile, ScrewMotion motion,
                            double accurate_within, double twist, std::shared_ptr<const HelicalDistanceTable> table)
      : ScrewWall(std::move(name), std::move(profile), motion, accurate_within), twist_(twist), table_(std::move(table)) {}

  WallSample sample(const Vec3& x, double t) const override;
  bool solid_contains(const Vec3& x, double t) const override;
  double section_angle(double z, double t) const override {
    return motion_.phase + motion_.omega_z * t + twist_ * z;
  }

 private:
  double twist_;
  std::shared_ptr<const HelicalDistanceTable> table_;
};

}  // namespace tsesim::geometry
