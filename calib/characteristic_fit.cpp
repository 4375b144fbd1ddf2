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

}  // namespace

Characteristic fit_characteristic(std::span<const OperatingPoint> points, bool neutral) {
  const std::size_t n = points.size();
  const std::size_t need = neutral ? 1 : 2;
  if (n < need)
    throw InputError(fmt::format("characteristic fit: a {} element needs at least {} operating points, got {}",
                                 neutral ? "flow-neutral" : "conveying", need, n));
  std::vector<double> v, dp, p, sp;
  bool all_errors = true;
  for (const auto& q : points) {
    v.push_back(q.v_star);
    dp.push_back(q.dp_star);
    p.push_back(q.p_star);
    sp.push_back(q.p_star_stderr);
    all_errors = all_errors && q.p_star_stderr > 0.0;
  }
  if (!all_errors) sp.clear();

  Characteristic c;
  c.neutral = neutral;
  c.points = n;
  if (neutral) {
    const auto pressure = fit_through_origin(v, dp);
    c.A0 = {-pressure.slope, std::sqrt(pressure.var_slope)};
    c.r2_pressure = pressure.r2;
    const auto power = fit_constant(p, sp);
    c.B0 = {power.value, std::sqrt(power.var_value)};
    c.r2_power = std::numeric_limits<double>::quiet_NaN();
    return c;
  }
  const auto pressure = fit_line(v, dp);
  intercepts(pressure, c.A1, c.A2);
  c.r2_pressure = pressure.r2;
  const auto power = fit_line(v, p, sp);
  intercepts(power, c.B1, c.B2);
  c.r2_power = power.r2;
  return c;
}

}  // namespace tsesim::calib
