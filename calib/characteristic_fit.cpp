#include "calib/characteristic_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <fmt/format.h>

#include "calib/linear_fit.hpp"
#include "common/errors.hpp"

namespace tsesim::calib {
namespace {

// Standard errors a conveying element's power slope must reach to be kept (characteristic_fit.hpp).
constexpr double kPowerSlopeStandardErrors = 2.0;

// (a, b) of y = a + b x -> (root -a/b, intercept a) with propagated errors.
void intercepts(const LineFit& f, Estimate& root, Estimate& intercept) {
  const double a = f.intercept, b = f.slope;
  intercept = {a, std::sqrt(f.var_intercept)};
  if (b == 0.0) {
    root = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
    return;
  }
  const double var = f.var_intercept / (b * b) + a * a * f.var_slope / (b * b * b * b) - 2.0 * a * f.cov / (b * b * b);
  root = {-a / b, std::sqrt(std::max(0.0, var))};
}

// Errors of y (empty: unknown) and of x (empty: none known) -> the effective errors for slope b, or empty when the
// fit must stay unweighted (y's noise unknown, or some point would get a zero error).
std::vector<double> effective_errors(std::span<const double> sy, std::span<const double> sx, double b) {
  if (sy.empty()) return {};
  std::vector<double> s(sy.begin(), sy.end());
  for (std::size_t i = 0; i < s.size(); ++i) {
    s[i] = std::hypot(sy[i], sx.empty() ? 0.0 : b * sx[i]);
    if (!(s[i] > 0.0)) return {};
  }
  return s;
}

// Fits `fit(errors)` with effective errors, refining the slope they rest on; `slope_of` reads it from a fit.
template <class Fit, class Slope>
auto effective_variance_fit(std::span<const double> sy, std::span<const double> sx, Fit fit, Slope slope_of) {
  auto f = fit(std::vector<double>{});
  for (int it = 0; it < 20; ++it) {
    const double b = slope_of(f);
    const auto s = effective_errors(sy, sx, b);
    if (s.empty()) break;
    f = fit(s);
    if (std::abs(slope_of(f) - b) <= 1e-13 * std::abs(b)) break;
  }
  return f;
}

// The degrees of freedom of a fit's errors: its scatter's, or the fewest of the point errors it was weighted by
// (0 when one of those is unknown, or the fit was weighted by none).
int error_dof(std::size_t scatter_dof, std::span<const OperatingPoint> points, bool by_v, bool by_p) {
  if (scatter_dof > 0) return static_cast<int>(scatter_dof);
  if (!by_v && !by_p) return 0;
  int dof = std::numeric_limits<int>::max();
  for (const auto& q : points) {
    if (by_v) dof = std::min(dof, q.v_star_dof);
    if (by_p) dof = std::min(dof, q.p_star_dof);
  }
  return std::max(dof, 0);
}

}  // namespace

Characteristic fit_characteristic(std::span<const OperatingPoint> points, bool neutral) {
  const std::size_t n = points.size();
  const std::size_t need = neutral ? 1 : 2;
  if (n < need)
    throw InputError(fmt::format("characteristic fit: a {} element needs at least {} operating points, got {}",
                                 neutral ? "flow-neutral" : "conveying", need, n));
  std::vector<double> v, dp, p, sp, sv;
  bool p_errors = true, v_errors = true;
  for (const auto& q : points) {
    v.push_back(q.v_star);
    dp.push_back(q.dp_star);
    p.push_back(q.p_star);
    sp.push_back(q.p_star_stderr);
    sv.push_back(q.v_star_stderr);
    p_errors = p_errors && q.p_star_stderr > 0.0;
    v_errors = v_errors && q.v_star_stderr > 0.0;
  }
  if (!p_errors) sp.clear();
  if (!v_errors) sv.clear();
  // Δp* is exact: its own error is zero, so with V* errors the pressure fit is weighted by |b| σ_V alone.
  const std::vector<double> sdp = v_errors ? std::vector<double>(n, 0.0) : std::vector<double>{};

  Characteristic c;
  c.neutral = neutral;
  c.points = n;
  // A constant power: the (error-weighted) mean of P*, whose V* errors do not matter.
  const auto constant_power = [&] {
    const auto power = fit_constant(p, sp);
    c.power_constant = true;
    c.B0 = {power.value, std::sqrt(power.var_value)};
    c.B1 = c.B2 = {};
    c.power_error_dof = error_dof(power.scatter_dof, points, false, p_errors);
    c.r2_power = std::numeric_limits<double>::quiet_NaN();
  };
  if (neutral) {
    const auto pressure = effective_variance_fit(
        sdp, sv, [&](const std::vector<double>& s) { return fit_through_origin(v, dp, s); },
        [](const ProportionalFit& f) { return f.slope; });
    c.A0 = {-pressure.slope, std::sqrt(pressure.var_slope)};
    c.r2_pressure = pressure.r2;
    c.pressure_error_dof = error_dof(pressure.scatter_dof, points, v_errors, false);
    c.power_slope_t = c.power_slope_threshold = std::numeric_limits<double>::quiet_NaN();
    constant_power();
    return c;
  }
  auto line_slope = [](const LineFit& f) { return f.slope; };
  const auto pressure = effective_variance_fit(
      sdp, sv, [&](const std::vector<double>& s) { return fit_line(v, dp, s); }, line_slope);
  intercepts(pressure, c.A1, c.A2);
  c.r2_pressure = pressure.r2;
  c.pressure_error_dof = error_dof(pressure.scatter_dof, points, v_errors, false);
  const auto power = effective_variance_fit(
      sp, sv, [&](const std::vector<double>& s) { return fit_line(v, p, s); }, line_slope);
  intercepts(power, c.B1, c.B2);
  c.r2_power = power.r2;
  c.power_error_dof = error_dof(power.scatter_dof, points, v_errors && p_errors, p_errors);
  const double sb = std::sqrt(power.var_slope);
  c.power_slope_t = power.slope == 0.0 ? 0.0 : sb > 0.0 ? std::abs(power.slope) / sb : std::numeric_limits<double>::infinity();
  c.power_slope_threshold = kPowerSlopeStandardErrors;
  // A slope known without error (exact points) is significant however small; one of zero is not.
  if (c.power_slope_t < c.power_slope_threshold) constant_power();
  return c;
}

}  // namespace tsesim::calib
