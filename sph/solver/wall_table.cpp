#include "sph/solver/wall_table.hpp"

#include <algorithm>
#include <cmath>

namespace tsesim::sph {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Composite Simpson over [a, b] with n (even) intervals.
template <class Fn>
double simpson(Fn&& fn, double a, double b, int n) {
  if (b <= a) return 0.0;
  const double hstep = (b - a) / n;
  double s = fn(a) + fn(b);
  for (int i = 1; i < n; ++i) s += (i % 2 ? 4.0 : 2.0) * fn(a + i * hstep);
  return s * hstep / 3.0;
}

// The sphere of radius s about the particle cuts the half-space (depth beyond q) in a cap, mu = cos(theta)
// in [q/s, 1]. Spherical shells reduce each integral to one dimension in s.
template <class K>
double pressure_integral(double q) {
  q = std::max(q, 0.0);
  // -∫ w'(s) cos(theta) dA: the cap integral of cos(theta) is pi (s^2 - q^2).
  const auto integrand = [q](double s) { return -K::dw(s) * kPi * (s * s - q * q); };
  return K::sigma * simpson(integrand, q, 2.0, 4000);
}

template <class K>
double viscous_integral(double q, double beta_max) {
  q = std::max(q, 0.0);
  const auto cap_beta = [q, beta_max](double s) {
    // ∫_{q/s}^{1} min(beta_max, mu s / q) dmu, times 2 pi s^2 below.
    const double mu0 = q / s;
    if (q <= 0.0) return beta_max * (1.0 - mu0);
    const double muc = beta_max * q / s;
    if (muc >= 1.0) return (s / (2.0 * q)) * (1.0 - mu0 * mu0);
    return (s / (2.0 * q)) * (muc * muc - mu0 * mu0) + beta_max * (1.0 - muc);
  };
  const auto integrand = [&](double s) { return -K::f(s) * 2.0 * kPi * s * s * cap_beta(s); };
  return K::sigma * simpson(integrand, std::max(q, 1e-12), 2.0, 4000);
}

}  // namespace

double half_space_pressure(KernelKind kernel, double q) {
  return with_kernel(kernel, [q](auto k) { return pressure_integral<decltype(k)>(q); });
}

double half_space_viscous(KernelKind kernel, double q, double beta_max) {
  return with_kernel(kernel, [q, beta_max](auto k) { return viscous_integral<decltype(k)>(q, beta_max); });
}

WallTable::WallTable(KernelKind kernel, double h, double beta_max, int samples)
    : h_(h), inv_step_((samples - 1) / (2.0 * h)), gp_(samples), gv_(samples) {
  for (int i = 0; i < samples; ++i) {
    const double q = 2.0 * i / (samples - 1);
    gp_[i] = half_space_pressure(kernel, q) / h;
    gv_[i] = half_space_viscous(kernel, q, beta_max) / (h * h);
  }
}

}  // namespace tsesim::sph
