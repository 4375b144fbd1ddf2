#pragma once
// The tests' wide C15 (tests/sph/data/wide_C15.json): a C15 on NANO16's bore with 0.6 mm clearances, which a coarse
// spacing resolves, so that an element run of a few hundred steps fits a test.
#include <string>

#include "sph/geometry/element_geometry.hpp"
#include "sph/scene/element_scene.hpp"

namespace tsesim::testing {

inline const geometry::ElementGeometry& wide_c15() {
  static const auto g =
      geometry::ElementGeometry::load(std::string(TSESIM_SOURCE_DIR) + "/tests/sph/data/wide_C15.json");
  return g;
}

// A coarse run of it: dx = 0.5 mm, the start packed for this many steps.
inline sph::ElementRunOptions coarse_wide_run(int packing_steps) {
  sph::ElementRunOptions o;
  o.dx = 0.5e-3;
  o.packing_steps = packing_steps;
  return o;
}

}  // namespace tsesim::testing
