#pragma once
// Least-squares fits for the element characteristics: a straight line y = a + b x, a line through the origin
// y = b x, and a constant y = c. Each gives its parameters' covariance and R^2.
//
// Without measurement errors the covariance is s^2 (X^T X)^-1 with s^2 = SSE/(n - p), the textbook unbiased
// estimate; it is NaN when n = p (the points fix the line and say nothing about its scatter).
// With errors σ_i (weights 1/σ_i^2) the covariance is (X^T W X)^-1, scaled up by χ^2/(n - p) when the points scatter
// more than their errors say (the Particle Data Group's scale factor): an SPH stderr that misses some noise then
// does not make the fit look better than its points.
// Each fit says how many degrees of freedom its covariance rests on, for Student quantiles: n - p when it comes
// from the scatter about the fit (no errors, or scaled up by χ^2/(n - p)), 0 when it comes from the points' own
// errors (whose degrees of freedom the caller knows).
// R^2 = 1 - SSE/SST with SST about the (weighted) mean for the line and the constant; for the line through the
// origin SST = Σ w y^2 (uncentred), the usual convention for a model without intercept.
#include <cstddef>
#include <span>

namespace tsesim::calib {

struct LineFit {
  double intercept = 0.0, slope = 0.0;
  double var_intercept = 0.0, var_slope = 0.0, cov = 0.0;
  double r2 = 0.0;
  double chi2 = 0.0;  // Σ w r^2 (w = 1 without errors)
  std::size_t n = 0;
  std::size_t scatter_dof = 0;
};

struct ProportionalFit {
  double slope = 0.0, var_slope = 0.0;
  double r2 = 0.0;
  std::size_t n = 0;
  std::size_t scatter_dof = 0;
};

struct ConstantFit {
  double value = 0.0, var_value = 0.0;
  std::size_t n = 0;
  std::size_t scatter_dof = 0;
};

// `sigma_y` empty: unweighted; otherwise one positive error per point.
LineFit fit_line(std::span<const double> x, std::span<const double> y, std::span<const double> sigma_y = {});
ProportionalFit fit_through_origin(std::span<const double> x, std::span<const double> y,
                                   std::span<const double> sigma_y = {});
ConstantFit fit_constant(std::span<const double> y, std::span<const double> sigma_y = {});

}  // namespace tsesim::calib
