#include "sph/geometry/helical_screw.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tsesim::geometry {

namespace {

// Coarse samples of the bracket before the local refinement; the accuracy test against brute force on the
// most twisted element (C10) is what fixes this number.
constexpr int kScanIntervals = 8;

// Brent's minimisation (golden section with parabolic steps) of f on [a, b], starting from x inside it
// with known value fx; stops when x is known to within `tol`.
template <class F>
double brent_minimum(const F& f, double a, double b, double x, double fx, double tol) {
  constexpr double golden = 0.3819660112501051, sqrt_eps = 1.4901161193847656e-08;
  double w = x, v = x, fw = fx, fv = fx, d = 0.0, e = 0.0;
  for (int iter = 0; iter < 100; ++iter) {
    const double xm = 0.5 * (a + b), tol1 = sqrt_eps * std::abs(x) + tol / 3.0, tol2 = 2.0 * tol1;
    if (std::abs(x - xm) <= tol2 - 0.5 * (b - a)) break;
    bool parabolic = false;
    if (std::abs(e) > tol1) {
      double r = (x - w) * (fx - fv), q = (x - v) * (fx - fw), p = (x - v) * q - (x - w) * r;
      q = 2.0 * (q - r);
      if (q > 0.0) p = -p;
      q = std::abs(q);
      const double e_prev = e;
      e = d;
      if (std::abs(p) < std::abs(0.5 * q * e_prev) && p > q * (a - x) && p < q * (b - x)) {
        d = p / q;
        const double u = x + d;
        if (u - a < tol2 || b - u < tol2) d = x < xm ? tol1 : -tol1;
        parabolic = true;
      }
    }
    if (!parabolic) {
      e = x < xm ? b - x : a - x;
      d = golden * e;
    }
    const double u = x + (std::abs(d) >= tol1 ? d : (d > 0.0 ? tol1 : -tol1));
    const double fu = f(u);
    if (fu <= fx) {
      (u < x ? b : a) = x;
      v = w, fv = fw, w = x, fw = fx, x = u, fx = fu;
    } else {
      (u < x ? a : b) = u;
      if (fu <= fw || w == x) {
        v = w, fv = fw, w = u, fw = fu;
      } else if (fu <= fv || v == x || v == w) {
        v = u, fv = fu;
      }
    }
  }
  return x;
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
  const auto far_field = [&](double lower) {
    const Vec3 n = surface_normal(rotated(h0.normal, theta0));
    return WallSample{sign * lower, n, velocity_at(x - sign * lower * n)};
  };
  if (bound > accurate_) return far_field(bound);

  // Near the wall: g(dz*) ≤ g(0) = |d2(0)| and g(dz) ≥ |dz| bound |dz*| by |d2(0)|; for c < 1 the Lipschitz
  // bound tightens that to 2c|d2(0)|/(1 + c²).
  const double d0 = std::abs(h0.distance);
  const double half = c < 1.0 ? 2.0 * c * d0 / (1.0 + c * c) : d0;
  double dz_best = 0.0;
  if (half > 0.0) {
    const double step = 2.0 * half / kScanIntervals;
    double g_best = d0, d2_prev = 0.0, lower = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= kScanIntervals; ++i) {
      const double dz = -half + i * step;
      const double d2 = std::abs(section(dz).distance), gi = std::hypot(d2, dz);
      if (gi < g_best) g_best = gi, dz_best = dz;
      // Between two samples d2 ≥ (d2_a + d2_b − c·step)/2 (Lipschitz), and |dz| ≥ its value nearer to 0.
      if (i > 0) {
        const double dz_near = dz - step < 0.0 && dz > 0.0 ? 0.0 : std::min(std::abs(dz), std::abs(dz - step));
        lower = std::min(lower, std::hypot(std::max(0.0, 0.5 * (d2 + d2_prev - c * step)), dz_near));
      }
      d2_prev = d2;
    }
    // The whole bracket is provably farther than accurate_within(): a lower bound will do.
    if (lower > accurate_) return far_field(lower);
    const auto g = [&](double z_off) { return std::hypot(section(z_off).distance, z_off); };
    // Near the minimum g is flat, so dz is found to about sqrt(ε)·g at best; 1e-7·g keeps the normal
    // (x − p)/|x − p| right to ~1e-7 and the distance to far below that.
    dz_best = brent_minimum(g, std::max(-half, dz_best - step), std::min(half, dz_best + step), dz_best, g_best,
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
