#include "sph/geometry/gap_survey.hpp"

#include <algorithm>
#include <limits>

#include "sph/geometry/surface_mesh.hpp"

namespace tsesim::geometry {

double smallest_screw_gap(const ElementGeometry& g, int per_wedge, int sections) {
  const auto w = g.walls(0.0, g.screw_screw_clearance() + g.screw_barrel_clearance());
  const double period = g.derived().period;
  // A disc's end faces are at its slab's bounds: sample just inside both of them.
  const double inset = 1e-9 * period;
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k <= sections; ++k) {
    const double z = period * k / sections;
    for (const double zs : {z - inset, z + inset}) {
      for (const auto& p : section_outline(*w.screw2, zs, 0.0, per_wedge))
        best = std::min(best, w.screw1->sample(Vec3(p.x(), p.y(), zs), 0.0).distance);
    }
  }
  return std::max(best, 0.0);
}

}  // namespace tsesim::geometry
