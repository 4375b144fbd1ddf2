#include "sph/diagnostics/box_cut.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "common/errors.hpp"

namespace tsesim::diag {
namespace {

double nearest_wall(const geometry::WallSet& walls, const Eigen::Vector3d& x, double t) {
  double d = std::numeric_limits<double>::infinity();
  for (const auto& w : walls) d = std::min(d, w->sample(x, t).distance);
  return d;
}

bool cut(const geometry::WallSet& walls, double t, const Eigen::Vector3d& lo, double edge, int levels) {
  const Eigen::Vector3d centre = lo + Eigen::Vector3d::Constant(0.5 * edge);
  const double d = nearest_wall(walls, centre, t);
  if (d < 0.0) return true;
  // Beyond a wall's exact range its distance is a lower bound, so "clear" is never wrongly concluded.
  if (d >= 0.5 * std::sqrt(3.0) * edge || levels == 0) return false;
  const double half = 0.5 * edge;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d sub = lo + half * Eigen::Vector3d(k & 1, (k >> 1) & 1, (k >> 2) & 1);
    if (cut(walls, t, sub, half, levels - 1)) return true;
  }
  return false;
}

}  // namespace

BoxCutTest wall_cut_test(const geometry::WallSet& walls, double t, int levels) {
  if (levels < 0 || levels > 6) throw InputError(fmt::format("box cut test: levels must be 0-6, got {}", levels));
  return [&walls, t, levels](const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
    return cut(walls, t, lo, (hi - lo).maxCoeff(), levels);
  };
}

}  // namespace tsesim::diag
