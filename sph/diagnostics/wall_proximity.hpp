#pragma once
// A census of how close the particles sit to the walls: how many are within reach of two walls at once (tip land
// and barrel, the two screws where they meet), and how many within a quarter and a half spacing of their nearest
// wall. The wall terms' viscous traction is a sum over these particles, so a run whose near-wall layers differ
// (p_bg, the start) takes a different power from the screws for the same flow; this shows where.
#include <cstddef>

#include "sph/geometry/wall.hpp"
#include "sph/solver/box.hpp"
#include "sph/solver/particles.hpp"

namespace tsesim::diag {

struct WallProximityCensus {
  std::size_t in_clearances = 0;  // particles within reach of two walls or more
  double mean_clearance = 0.0;    // [m], the sum of their two smallest wall distances, averaged over them
  std::size_t within_quarter_spacing = 0, within_half_spacing = 0;  // of their nearest wall
};

// The signed distances from x to its nearest and second-nearest wall [m] (infinity where there are fewer walls).
struct TwoNearestWalls {
  double first, second;
};
TwoNearestWalls two_nearest_walls(const geometry::WallSet& walls, const geometry::Vec3& x, double t);

WallProximityCensus wall_proximity_census(const sph::Particles& p, const geometry::WallSet& walls, double t,
                                          double reach, double spacing);

// The fluid volume within `thickness` of a wall, by `samples` points drawn uniformly in the box (a fixed seed, so
// it is the same every run). Times N/V_free it is the count of particles a layer of that thickness holds where the
// particles fill it as densely as the bulk, against which within_half_spacing reads.
double near_wall_volume(const geometry::WallSet& walls, const sph::Box& box, double t, double thickness,
                        std::size_t samples);

}  // namespace tsesim::diag
