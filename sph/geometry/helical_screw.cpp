#include "sph/geometry/helical_screw.hpp"

#include <algorithm>
#include <cmath>

namespace tsesim::geometry {

namespace {

// Coarse samples of the bracket before the local refinement; the accuracy test against brute force on the
// most twisted element (C10) is what fixes this number.
constexpr int kScanIntervals = 12;
constexpr double kGolden = 0.6180339887498949;

// Golden-section minimum of f on [lo, hi] to within `tol`; returns the abscissa.
template <class F>
double golden_minimum(const F& f, double lo, double hi, double tol) {
  double x1 = hi - kGolden * (hi - lo), x2 = lo + kGolden * (hi - lo);
  double f1 = f(x1), f2 = f(x2);
  while (hi - lo > tol) {
    if (f1 <= f2) {
      hi = x2, x2 = x1, f2 = f1;
      x1 = hi - kGolden * (hi - lo), f1 = f(x1);
    } else {
      lo = x1, x1 = x2, f1 = f2;
      x2 = lo + kGolden * (hi - lo), f2 = f(x2);
    }
  }
  return f1 <= f2 ? x1 : x2;
}

}  // namespace

bool HelicalScrewWall::solid_contains(const Vec3& x, double t) const {
  return profile_->contains(rotated(relative(x), -section_angle(x.z(), t)));
}

WallSample HelicalScrewWall::sample(const Vec3& x, double t) const {
  const Vec2 q = relative(x);
  const double theta0 = section_angle(x.z(), t);
  const auto section = [&](double dz) { return profile_->nearest(rotated(q, -(theta0 + twist_ * dz))); };
  const auto h0 = section(0.0);
  const double sign = h0.distance < 0.0 ? -1.0 : 1.0;
  // d2 changes with dz at most at rate c (a rotation by twist·dz moves q by |q|·twist·dz, and the profile's
  // points by at most Ra·twist·dz), so the 3-D distance is at least |d2(0)| / sqrt(1 + c²).
  const double c = std::min(q.norm(), profile_->tip_radius()) * std::abs(twist_);
  const double bound = std::abs(h0.distance) / std::sqrt(1.0 + c * c);

  // Normal of the helical surface from the section normal: grad of f(R(−twist z) q) has z-part −twist n·(Jq).
  const auto surface_normal = [&](const Vec2& n2) {
    const Vec3 n(n2.x(), n2.y(), -twist_ * (n2.y() * q.x() - n2.x() * q.y()));
    return Vec3(n.normalized());
  };
  if (bound > accurate_) {
    const Vec3 n = surface_normal(rotated(h0.normal, theta0));
    return {sign * bound, n, velocity_at(x - sign * bound * n)};
  }

  // Near the wall: g(dz*) ≤ g(0) = |d2(0)| and g(dz) ≥ |dz| bound |dz*| by |d2(0)|; for c < 1 the Lipschitz
  // bound tightens that to 2c|d2(0)|/(1 + c²).
  const double d0 = std::abs(h0.distance);
  const double half = c < 1.0 ? 2.0 * c * d0 / (1.0 + c * c) : d0;
  const auto g = [&](double dz) { return std::hypot(section(dz).distance, dz); };
  double dz_best = 0.0;
  if (half > 0.0) {
    const double step = 2.0 * half / kScanIntervals;
    double g_best = d0;
    for (int i = 0; i <= kScanIntervals; ++i) {
      const double dz = -half + i * step;
      const double gi = g(dz);
      if (gi < g_best) g_best = gi, dz_best = dz;
    }
    // Near the minimum g is flat, so dz is found to about sqrt(ε)·g at best; 1e-7·g keeps the normal
    // (x − p)/|x − p| right to ~1e-7 and the distance to far below that.
    dz_best = golden_minimum(g, std::max(-half, dz_best - step), std::min(half, dz_best + step),
                             1e-7 * std::max(g_best, 1e-6 * accurate_));
  }
  const double angle = theta0 + twist_ * dz_best;
  const auto h = section(dz_best);
  const Vec2 p2 = rotated(h.point, angle) + motion_.axis;
  const Vec3 p(p2.x(), p2.y(), x.z() + dz_best);
  const double d = (x - p).norm();
  const Vec3 n = d > 1e-9 * profile_->tip_radius() ? Vec3(sign * (x - p) / d) : surface_normal(rotated(h.normal, angle));
  return {sign * d, n, velocity_at(p)};
}

}  // namespace tsesim::geometry
