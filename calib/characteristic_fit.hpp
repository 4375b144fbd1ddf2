#pragma once
// Pressure and power characteristics of one element from its operating points (thesis Eqs. 2.7-2.8, Table 4.1):
//   conveying (and any element that is not flow-neutral): Δp* = A2 (1 - V*/A1), P* = B2 (1 - V*/B1)
//   flow-neutral (K60 for three flights, see mirror.hpp for the rule): Δp* = -A0 V*, P* = B0
// Δp* is set exactly by the body force, so Δp* on V* is fitted without weights; P* on V* is weighted by the P*
// standard errors when every point has one. The errors of V* are not propagated into the fits: at the noise of a
// converged run (stderr/|V*| of a per cent) the bias this leaves in the slope, var(V* noise)/var(V*), is below
// 1e-3 for points spread over the characteristic.
// From a line y = a + b x: A2 = a and A1 = -a/b, with the delta-method variance
//   var A1 = var a / b^2 + a^2 var b / b^4 - 2 a cov(a,b) / b^3,
// and the same for B2, B1. A line with b = 0 has no finite root: A1 (or B1) is then infinite.
#include <cstddef>
#include <span>

namespace tsesim::calib {

struct OperatingPoint {
  double v_star;
  double dp_star;
  double p_star;
  double p_star_stderr = 0.0;  // 0 when unknown
};

struct Estimate {
  double value = 0.0;
  double stderr_value = 0.0;
};

struct Characteristic {
  bool neutral = false;
  Estimate A1, A2, B1, B2;  // when !neutral
  Estimate A0, B0;          // when neutral
  double r2_pressure = 0.0;
  double r2_power = 0.0;  // for a neutral element there is no slope to explain: NaN
  std::size_t points = 0;
};

Characteristic fit_characteristic(std::span<const OperatingPoint> points, bool neutral);

}  // namespace tsesim::calib
