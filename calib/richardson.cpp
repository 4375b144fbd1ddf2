#include "calib/richardson.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tsesim::calib {

namespace {

struct LineFit {
  double q0, b, q0_variance, chi2;
};

// Weighted least squares of value = q0 + b x over the points, x = dx^p.
LineFit fit_at_order(const std::vector<SpacingValue>& pts, double p) {
  double s = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const auto& q : pts) {
    const double w = 1.0 / (q.stderr * q.stderr), x = std::pow(q.dx, p);
    s += w;
    sx += w * x;
    sy += w * q.value;
    sxx += w * x * x;
    sxy += w * x * q.value;
  }
  const double det = s * sxx - sx * sx;
  LineFit f;
  f.b = (s * sxy - sx * sy) / det;
  f.q0 = (sxx * sy - sx * sxy) / det;
  f.q0_variance = sxx / det;
  f.chi2 = 0.0;
  for (const auto& q : pts) {
    const double r = (q.value - f.q0 - f.b * std::pow(q.dx, p)) / q.stderr;
    f.chi2 += r * r;
  }
  return f;
}

}  // namespace

double Extrapolation::finest_relative_error() const { return std::abs(finest_value - limit) / std::abs(limit); }

std::optional<Extrapolation> extrapolate_to_zero_spacing(std::vector<SpacingValue> pts, double assumed_order) {
  if (pts.size() < 2) return std::nullopt;
  std::sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) { return a.dx < b.dx; });
  for (std::size_t k = 0; k < pts.size(); ++k) {
    if (!(pts[k].dx > 0.0 && pts[k].stderr > 0.0) || !std::isfinite(pts[k].value)) return std::nullopt;
    if (k > 0 && pts[k].dx == pts[k - 1].dx) return std::nullopt;
  }
  Extrapolation e;
  e.finest_dx = pts.front().dx;
  e.finest_value = pts.front().value;
  if (pts.size() == 2) {
    const LineFit f = fit_at_order(pts, assumed_order);
    e.limit = f.q0;
    e.slope = f.b;
    e.limit_stderr = std::sqrt(f.q0_variance);
    e.order = e.order_low = e.order_high = assumed_order;
    return e;
  }
  // The chi2 profile over the order on a fine grid: its minimum is the observed order, the orders within one unit of
  // it its range, and q0 over that range adds to its statistical error.
  constexpr int kSteps = 701;
  std::vector<LineFit> fits(kSteps);
  std::size_t best = 0;
  for (int k = 0; k < kSteps; ++k) {
    fits[k] = fit_at_order(pts, kMinOrder + (kMaxOrder - kMinOrder) * k / (kSteps - 1));
    if (fits[k].chi2 < fits[best].chi2) best = static_cast<std::size_t>(k);
  }
  const auto order_at = [](std::size_t k) { return kMinOrder + (kMaxOrder - kMinOrder) * k / (kSteps - 1.0); };
  double lo = fits[best].q0, hi = lo;
  std::size_t klo = best, khi = best;
  for (std::size_t k = 0; k < fits.size(); ++k)
    if (fits[k].chi2 <= fits[best].chi2 + 1.0) {
      lo = std::min(lo, fits[k].q0);
      hi = std::max(hi, fits[k].q0);
      klo = std::min(klo, k);
      khi = std::max(khi, k);
    }
  e.limit = fits[best].q0;
  e.slope = fits[best].b;
  const double order_spread = 0.5 * (hi - lo);
  e.limit_stderr = std::sqrt(fits[best].q0_variance + order_spread * order_spread);
  e.order = order_at(best);
  e.order_low = order_at(klo);
  e.order_high = order_at(khi);
  e.order_observed = true;
  e.reduced_chi2 = pts.size() > 3 ? fits[best].chi2 / static_cast<double>(pts.size() - 3) : 0.0;
  return e;
}

}  // namespace tsesim::calib
