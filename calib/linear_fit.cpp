#include "calib/linear_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <fmt/format.h>

#include "common/errors.hpp"

namespace tsesim::calib {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<double> weights(std::size_t n, std::span<const double> sigma) {
  if (sigma.empty()) return std::vector<double>(n, 1.0);
  if (sigma.size() != n) throw InputError(fmt::format("fit: {} points but {} errors", n, sigma.size()));
  std::vector<double> w(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!(sigma[i] > 0.0) || !std::isfinite(sigma[i]))
      throw InputError(fmt::format("fit: the error of point {} must be positive and finite, got {}", i, sigma[i]));
    w[i] = 1.0 / (sigma[i] * sigma[i]);
  }
  return w;
}

void require_points(std::size_t n, std::size_t need, std::size_t ny) {
  if (n != ny) throw InputError(fmt::format("fit: {} x values but {} y values", n, ny));
  if (n < need) throw InputError(fmt::format("fit: needs at least {} points, got {}", need, n));
}

// Factor on (X^T W X)^-1: s^2 without errors, the PDG scale factor max(1, χ^2/dof) with them.
double covariance_scale(double chi2, std::size_t n, std::size_t params, bool weighted) {
  const double dof = static_cast<double>(n) - static_cast<double>(params);
  if (!weighted) return dof > 0 ? chi2 / dof : kNaN;
  return dof > 0 ? std::max(1.0, chi2 / dof) : 1.0;
}

// The degrees of freedom of that covariance when it rests on the scatter, else 0 (see the header).
std::size_t scatter_dof(double chi2, std::size_t n, std::size_t params, bool weighted) {
  if (n <= params) return 0;
  const std::size_t dof = n - params;
  return !weighted || chi2 > static_cast<double>(dof) ? dof : 0;
}

}  // namespace

LineFit fit_line(std::span<const double> x, std::span<const double> y, std::span<const double> sigma_y) {
  const std::size_t n = x.size();
  require_points(n, 2, y.size());
  const auto w = weights(n, sigma_y);
  double sw = 0.0, mx = 0.0, my = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    sw += w[i];
    mx += w[i] * x[i];
    my += w[i] * y[i];
  }
  mx /= sw;
  my /= sw;
  double sxx = 0.0, sxy = 0.0, syy = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    sxx += w[i] * (x[i] - mx) * (x[i] - mx);
    sxy += w[i] * (x[i] - mx) * (y[i] - my);
    syy += w[i] * (y[i] - my) * (y[i] - my);
  }
  if (!(sxx > 0.0)) throw InputError("fit: all x values are equal, the slope is undefined");
  LineFit f;
  f.n = n;
  f.slope = sxy / sxx;
  f.intercept = my - f.slope * mx;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = y[i] - f.intercept - f.slope * x[i];
    f.chi2 += w[i] * r * r;
  }
  f.r2 = syy > 0.0 ? 1.0 - f.chi2 / syy : 1.0;
  // (X^T W X)^-1 in the centred form: var b = 1/Sxx, var a = 1/Σw + x̄^2/Sxx, cov = -x̄/Sxx.
  const double scale = covariance_scale(f.chi2, n, 2, !sigma_y.empty());
  f.var_slope = scale / sxx;
  f.var_intercept = scale * (1.0 / sw + mx * mx / sxx);
  f.cov = -scale * mx / sxx;
  f.scatter_dof = scatter_dof(f.chi2, n, 2, !sigma_y.empty());
  return f;
}

ProportionalFit fit_through_origin(std::span<const double> x, std::span<const double> y,
                                   std::span<const double> sigma_y) {
  const std::size_t n = x.size();
  require_points(n, 1, y.size());
  const auto w = weights(n, sigma_y);
  double sxx = 0.0, sxy = 0.0, syy = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    sxx += w[i] * x[i] * x[i];
    sxy += w[i] * x[i] * y[i];
    syy += w[i] * y[i] * y[i];
  }
  if (!(sxx > 0.0)) throw InputError("fit through the origin: all x values are zero, the slope is undefined");
  ProportionalFit f;
  f.n = n;
  f.slope = sxy / sxx;
  double chi2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) chi2 += w[i] * (y[i] - f.slope * x[i]) * (y[i] - f.slope * x[i]);
  f.r2 = syy > 0.0 ? 1.0 - chi2 / syy : 1.0;
  f.var_slope = covariance_scale(chi2, n, 1, !sigma_y.empty()) / sxx;
  f.scatter_dof = scatter_dof(chi2, n, 1, !sigma_y.empty());
  return f;
}

ConstantFit fit_constant(std::span<const double> y, std::span<const double> sigma_y) {
  const std::size_t n = y.size();
  require_points(n, 1, n);
  const auto w = weights(n, sigma_y);
  double sw = 0.0, m = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    sw += w[i];
    m += w[i] * y[i];
  }
  m /= sw;
  double chi2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) chi2 += w[i] * (y[i] - m) * (y[i] - m);
  return {m, covariance_scale(chi2, n, 1, !sigma_y.empty()) / sw, n, scatter_dof(chi2, n, 1, !sigma_y.empty())};
}

}  // namespace tsesim::calib
