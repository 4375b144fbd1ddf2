#pragma once
// One screw element in its figure-eight barrel: the exact profile, the derived quantities, and the three
// walls the SPH solver queries. Screw 1 turns about the z axis, screw 2 about (a, 0), turned by π/z for an
// even number of flights; both by the same angle (co-rotating, see screw_wall.hpp for the sense).
#include <memory>
#include <string>

#include "sph/geometry/barrel.hpp"
#include "sph/geometry/element_spec.hpp"
#include "sph/geometry/profile.hpp"
#include "sph/geometry/screw_wall.hpp"

namespace tsesim::geometry {

struct DerivedQuantities {
  double free_area;      // A_free: bore minus both screws, the same at every z [m²]
  double free_volume;    // V_free = A_free · length [m³]
  double length;         // [m]
  double period;         // shortest axial period: T/z, or the discs that turn by 2π/z [m]
  double tip_angle;      // α of the ideal profile [rad]
  double channel_depth;  // barrel radius minus root radius [m]
};

struct Box {
  Vec3 lo, hi;
};

struct ElementWalls {
  std::shared_ptr<const BarrelWall> barrel;
  std::shared_ptr<const ScrewWall> screw1, screw2;
  WallSet all() const { return {barrel, screw1, screw2}; }
  bool is_fluid(const Vec3& x, double t) const {
    return barrel->bore().contains({x.x(), x.y()}) && !screw1->solid_contains(x, t) && !screw2->solid_contains(x, t);
  }
};

class ElementGeometry {
 public:
  // Throws GeometryError for an impossible combination.
  ElementGeometry(MachineSpec machine, ElementSpec element);
  // Reads configs/elements/<name>.json (or a path) and its machine; errors name the file and the field.
  static ElementGeometry load(const std::string& element_name);

  const MachineSpec& machine() const { return machine_; }
  const ElementSpec& element() const { return element_; }
  const ScrewProfile& profile() const { return *profile_; }
  const FigureEightBore& bore() const { return bore_; }
  // Gap between the screws in a cross-section (for kneading discs, including their extra erosion).
  double screw_screw_clearance() const { return 2.0 * profile_->params().erosion; }
  double screw_barrel_clearance() const { return 0.5 * machine_.barrel_bore - profile_->tip_radius(); }

  DerivedQuantities derived() const;
  // Screws at speed n [rev/s]; screw distances exact within `accurate_within` [m]. A conveying element's screws
  // read their distances from a HelicalDistanceTable of that spacing [m] when `table_spacing` > 0.
  ElementWalls walls(double speed_rev_s, double accurate_within, double table_spacing = 0.0) const;
  // The box [−D/2, a + D/2] × [−D/2, D/2] × [0, length] that holds the fluid.
  Box fluid_box() const;

 private:
  MachineSpec machine_;
  ElementSpec element_;
  std::shared_ptr<const ScrewProfile> profile_;
  FigureEightBore bore_;
};

}  // namespace tsesim::geometry
