// Kernels and the wall model's half-space integrals against exact properties.
#include <gtest/gtest.h>

#include <cmath>

#include "sph/solver/kernel.hpp"
#include "sph/solver/wall_table.hpp"

namespace tsesim::sph {
namespace {

constexpr double kPi = 3.14159265358979323846;

template <class K>
double radial_integral(double (*g)(double)) {
  // Midpoint rule over q in [0, 2] of 4 pi q^2 g(q).
  const int n = 20000;
  double s = 0.0;
  for (int i = 0; i < n; ++i) {
    const double q = 2.0 * (i + 0.5) / n;
    s += 4.0 * kPi * q * q * g(q);
  }
  return K::sigma * s * 2.0 / n;
}

TEST(Kernel, CubicSplineIsNormalised) {
  EXPECT_NEAR(radial_integral<CubicSpline>(&CubicSpline::w), 1.0, 1e-8);
}

TEST(Kernel, WendlandC2IsNormalised) { EXPECT_NEAR(radial_integral<WendlandC2>(&WendlandC2::w), 1.0, 1e-8); }

template <class K>
void expect_derivatives_consistent() {
  for (double q = 0.05; q < 2.0; q += 0.0731) {
    const double fd = (K::w(q + 1e-6) - K::w(q - 1e-6)) / 2e-6;
    EXPECT_NEAR(K::dw(q), fd, 1e-6) << "q = " << q;
    EXPECT_NEAR(K::f(q) * q, K::dw(q), 1e-12) << "q = " << q;
  }
  EXPECT_EQ(K::w(2.0), 0.0);
  EXPECT_EQ(K::f(2.0), 0.0);
}

TEST(Kernel, DerivativesMatchFiniteDifferences) {
  expect_derivatives_consistent<CubicSpline>();
  expect_derivatives_consistent<WendlandC2>();
}

TEST(Kernel, LaplacianMomentIsOne) {
  // The Morris operator is exact for quadratic fields because -∫ F x^2 dV = 1 (integration by parts).
  const auto moment = [](auto k) {
    using K = decltype(k);
    const int n = 20000;
    double s = 0.0;
    for (int i = 0; i < n; ++i) {
      const double q = 2.0 * (i + 0.5) / n;
      s += -K::f(q) * 4.0 * kPi * q * q * q * q / 3.0;
    }
    return K::sigma * s * 2.0 / n;
  };
  EXPECT_NEAR(moment(CubicSpline{}), 1.0, 1e-7);
  EXPECT_NEAR(moment(WendlandC2{}), 1.0, 1e-7);
}

// ∫_0^2 g_p dq = S(0) - S(2) = 1/2, where S(q) is the kernel's mass beyond a plane at distance q.
TEST(WallTable, PressureIntegralIntegratesToHalfTheKernel) {
  for (auto kind : {KernelKind::cubic_spline, KernelKind::wendland_c2}) {
    const int n = 400;
    double s = 0.0;
    for (int i = 0; i < n; ++i) s += half_space_pressure(kind, 2.0 * (i + 0.5) / n);
    EXPECT_NEAR(s * 2.0 / n, 0.5, 1e-5) << kernel_name(kind);
    EXPECT_NEAR(half_space_pressure(kind, 2.0), 0.0, 1e-12);
  }
}

// The shell reduction against a brute-force Cartesian quadrature of -∫_H F (1 + d/r) dV at one distance.
TEST(WallTable, ViscousIntegralMatchesDirectQuadrature) {
  const double q = 0.6, beta_max = 5.0;
  const int n = 160;
  const double step = 4.0 / n;
  double s = 0.0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const double x = -2.0 + (i + 0.5) * step, y = -2.0 + (j + 0.5) * step, z = -2.0 + (k + 0.5) * step;
        const double depth = -z - q;  // particle at height q above the plane z = -q... below it is solid
        if (depth < 0.0) continue;
        const double r = std::sqrt(x * x + y * y + z * z);
        s += -CubicSpline::f(r) * std::min(beta_max, 1.0 + depth / q);
      }
  s *= CubicSpline::sigma * step * step * step;
  EXPECT_NEAR(half_space_viscous(KernelKind::cubic_spline, q, beta_max), s, 2e-3 * s);
}

TEST(WallTable, LookupScalesWithSmoothingLength) {
  const double h = 2e-4;
  const WallTable t(KernelKind::cubic_spline, h, 5.0);
  EXPECT_NEAR(t.pressure(0.7 * h), half_space_pressure(KernelKind::cubic_spline, 0.7) / h, 1e-4 / h);
  EXPECT_NEAR(t.viscous(0.7 * h), half_space_viscous(KernelKind::cubic_spline, 0.7, 5.0) / (h * h), 1e-3 / (h * h));
  EXPECT_EQ(t.pressure(2.0 * h), 0.0);
  EXPECT_EQ(t.viscous(3.0 * h), 0.0);
}

}  // namespace
}  // namespace tsesim::sph
