#pragma once
// Extrapolation of a coefficient to zero particle spacing (Richardson): values q(Δx) measured at several spacings,
// each with its statistical standard error, fitted by q = q0 + b Δx^p. With three spacings or more the order p is
// the observed one (the weighted least-squares fit over p), and q0's uncertainty covers both the statistical errors
// and the range of orders the data allow; with two the order is assumed. The numerical error of the value at the
// finest spacing is its distance from q0.
#include <optional>
#include <vector>

namespace tsesim::calib {

struct SpacingValue {
  double dx;      // [m] or any unit, the same for all
  double value;
  double stderr;  // statistical standard error, > 0
};

struct Extrapolation {
  double limit = 0.0;         // q0, the value at Δx -> 0
  double slope = 0.0;         // b
  double limit_stderr = 0.0;  // its uncertainty (statistical and from the order)
  double order = 0.0;         // p: observed with three spacings or more, else the assumed one
  double order_low = 0.0, order_high = 0.0;  // the orders within one unit of the best chi2 (equal when assumed)
  bool order_observed = false;
  double reduced_chi2 = 0.0;  // of the fit at the best order; 0 with two spacings
  double finest_dx = 0.0, finest_value = 0.0;
  // |finest_value - limit| / |limit|: the numerical error estimate of the finest spacing's value.
  double finest_relative_error() const;
};

// Orders searched for an observed order.
inline constexpr double kMinOrder = 0.5, kMaxOrder = 4.0;

// `assumed_order` is used with two spacings. Needs two spacings or more, all different; nullopt otherwise.
std::optional<Extrapolation> extrapolate_to_zero_spacing(std::vector<SpacingValue> points, double assumed_order = 1.0);

}  // namespace tsesim::calib
