#pragma once
// Pictures of an element: cross-section outlines (for plots) and a closed surface of both screws plus the
// barrel tube over the element length, written as legacy VTK polydata that ParaView opens.
#include <string>
#include <vector>

#include "sph/geometry/element_geometry.hpp"

namespace tsesim::geometry {

// Outline of a screw's cross-section at height z, in world coordinates [m], with the screws turned by an
// extra `turn` [rad] counter-clockwise from their position at t = 0.
std::vector<Vec2> section_outline(const ScrewWall& screw, double z, double turn, int per_wedge);

struct SurfaceMesh {
  std::vector<Vec3> points;               // [m]
  std::vector<std::vector<int>> polygons;  // indices into points
  std::vector<int> part;                   // per polygon: 0 barrel, 1 screw 1, 2 screw 2
};

// Surface of the element from z = 0 to its length, screws turned by `turn` [rad].
SurfaceMesh element_surface(const ElementGeometry& geometry, double turn);

// Legacy VTK (ASCII POLYDATA) text, with the part number as cell data.
std::string to_vtk(const SurfaceMesh& mesh, const std::string& title);

}  // namespace tsesim::geometry
