#pragma once
// The smallest 3-D distance between the two screws, which sets the particle spacing an SPH run needs. The
// clearance is set in the cross-section; across sections a steep helix comes closer (C10: about half of
// it), and at a kneading-block joint a disc touches the partner's next disc (their end faces share a plane).
#include "sph/geometry/element_geometry.hpp"

namespace tsesim::geometry {

// Minimum over a sampling of screw 2's surface (outline points × sections over one axial period, joints
// included from both sides) of the exact distance to screw 1 [m]; the sampling makes it an upper bound
// that converges with the sampling density.
double smallest_screw_gap(const ElementGeometry& geometry, int per_wedge = 60, int sections = 200);

}  // namespace tsesim::geometry
