#include "sph/scene/scene_checks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "sph/diagnostics/wall_proximity.hpp"

namespace tsesim::sph {

double narrowest_gap(const Simulation& sim) {
  const auto& walls = sim.setup().walls;
  const auto& p = sim.particles();
  double gap = std::numeric_limits<double>::infinity();
  if (walls.size() < 2) return gap;
  const double t = sim.time();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto [first, second] = diag::two_nearest_walls(walls, Vec3(p.x[i], p.y[i], p.z[i]), t);
    gap = std::min(gap, first + second);
  }
  return gap;
}

std::vector<std::string> scene_warnings(const Simulation& sim, const std::vector<Vec3>& tail) {
  std::vector<std::string> out;
  const auto& s = sim.setup();
  if (s.body_force.norm() > 0.0) {
    const double gap = narrowest_gap(sim), dx = s.numerics.dx;
    if (gap < kResolvedGapSpacings * dx * (1.0 - 1e-9))  // a gap of exactly 8 spacings, to rounding, is resolved
      out.push_back(fmt::format(
          "the narrowest gap between walls is {:.3g} particle spacings ({:.3g} mm): a pressure-driven flow needs {:g} "
          "or more to be resolved; below that the stability map's runs ended 10-345 % off the exact mean velocity",
          gap / dx, gap * 1e3, kResolvedGapSpacings));
  }
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  double scale = 0.0;
  for (const Vec3& v : tail) {
    lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
    scale = std::max(scale, v.norm());
  }
  const double spread = tail.size() < 2 ? 0.0 : (hi - lo).norm();
  if (scale > 0.0 && spread > kSteadyChange * scale)
    out.push_back(fmt::format("the mean velocity still moved by {:.3g} % of its size over the last {:g} % of the "
                              "run: it ended before the flow settled; run longer (duration_s)",
                              100.0 * spread / scale, 100.0 * kSteadyTail));
  return out;
}

}  // namespace tsesim::sph
