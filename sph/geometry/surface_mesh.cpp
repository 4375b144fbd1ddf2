#include "sph/geometry/surface_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

namespace tsesim::geometry {

namespace {

constexpr int kPerWedge = 24;          // outline points per half flight
constexpr int kSectionsPerTurn = 120;  // helical sections per pitch

// Appends the ring of section points at height z; returns the index of its first point.
int add_ring(SurfaceMesh& m, const std::vector<Vec2>& ring, double z) {
  const int first = static_cast<int>(m.points.size());
  for (const auto& p : ring) m.points.emplace_back(p.x(), p.y(), z);
  return first;
}

// Quads between two rings of equal size; `outward` keeps the polygon normals pointing out of the solid.
void add_band(SurfaceMesh& m, int lower, int upper, int n, int part, bool outward) {
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    if (outward)
      m.polygons.push_back({lower + i, lower + j, upper + j, upper + i});
    else
      m.polygons.push_back({lower + i, upper + i, upper + j, lower + j});
    m.part.push_back(part);
  }
}

void add_cap(SurfaceMesh& m, int ring, int n, int part, bool top) {
  std::vector<int> poly(n);
  for (int i = 0; i < n; ++i) poly[i] = ring + (top ? i : n - 1 - i);
  m.polygons.push_back(std::move(poly));
  m.part.push_back(part);
}

void add_screw(SurfaceMesh& m, const ElementGeometry& g, const ScrewWall& screw, double turn, int part) {
  const double L = g.element().length;
  const int n = static_cast<int>(section_outline(screw, 0.0, turn, kPerWedge).size());
  if (g.element().type == ElementType::conveying) {
    const int sections = std::max(2, static_cast<int>(std::ceil(kSectionsPerTurn * L / g.element().pitch)));
    int previous = -1, first = -1;
    for (int k = 0; k <= sections; ++k) {
      const double z = L * k / sections;
      const int ring = add_ring(m, section_outline(screw, z, turn, kPerWedge), z);
      if (previous >= 0) add_band(m, previous, ring, n, part, true);
      if (first < 0) first = ring;
      previous = ring;
    }
    add_cap(m, first, n, part, false);
    add_cap(m, previous, n, part, true);
    return;
  }
  // Kneading: one prism per disc, each closed by its own end faces.
  const double w = g.element().disc_width;
  for (int k = 0; k < g.element().discs; ++k) {
    const auto ring = section_outline(screw, (k + 0.5) * w, turn, kPerWedge);
    const int lower = add_ring(m, ring, k * w), upper = add_ring(m, ring, (k + 1) * w);
    add_band(m, lower, upper, n, part, true);
    add_cap(m, lower, n, part, false);
    add_cap(m, upper, n, part, true);
  }
}

}  // namespace

std::vector<Vec2> section_outline(const ScrewWall& screw, double z, double turn, int per_wedge) {
  const double angle = screw.section_angle(z, 0.0) + turn;
  auto ring = screw.profile().outline(per_wedge);
  for (auto& p : ring) p = rotated(p, angle) + screw.motion().axis;
  return ring;
}

SurfaceMesh element_surface(const ElementGeometry& g, double turn) {
  SurfaceMesh m;
  const auto ring = g.bore().outline(360);
  const int lower = add_ring(m, ring, 0.0), upper = add_ring(m, ring, g.element().length);
  add_band(m, lower, upper, static_cast<int>(ring.size()), 0, false);  // the barrel's solid is outside
  const auto walls = g.walls(0.0, 0.0);
  add_screw(m, g, *walls.screw1, turn, 1);
  add_screw(m, g, *walls.screw2, turn, 2);
  return m;
}

std::string to_vtk(const SurfaceMesh& m, const std::string& title) {
  std::string out = fmt::format("# vtk DataFile Version 3.0\n{}\nASCII\nDATASET POLYDATA\nPOINTS {} double\n", title,
                                m.points.size());
  for (const auto& p : m.points) out += fmt::format("{:.9g} {:.9g} {:.9g}\n", p.x(), p.y(), p.z());
  std::size_t size = 0;
  for (const auto& poly : m.polygons) size += poly.size() + 1;
  out += fmt::format("POLYGONS {} {}\n", m.polygons.size(), size);
  for (const auto& poly : m.polygons) {
    out += fmt::format("{}", poly.size());
    for (int i : poly) out += fmt::format(" {}", i);
    out += '\n';
  }
  out += fmt::format("CELL_DATA {}\nSCALARS part int 1\nLOOKUP_TABLE default\n", m.polygons.size());
  for (int p : m.part) out += fmt::format("{}\n", p);
  return out;
}

}  // namespace tsesim::geometry
