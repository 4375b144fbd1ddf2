#include "onedmodel/rtd.hpp"

#include <cmath>

#include "onedmodel/cvode_integrator.hpp"

namespace tsesim::oned {

namespace {

// Tridiagonal M: lower[i] = M(i, i-1), diag[i] = M(i, i), upper[i] = M(i, i+1).
struct Tridiagonal {
  std::vector<double> lower, diag, upper;

  void apply(const double* u, double* out) const {
    const std::size_t n = diag.size();
    for (std::size_t i = 0; i < n; ++i) {
      double v = diag[i] * u[i];
      if (i > 0) v += lower[i] * u[i - 1];
      if (i + 1 < n) v += upper[i] * u[i + 1];
      out[i] = v;
    }
  }
  // Solves M x = b (Thomas algorithm; M is column-diagonally dominant, so no pivoting is needed).
  std::vector<double> solve(std::vector<double> b) const {
    const std::size_t n = diag.size();
    std::vector<double> c(n), d(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double m = diag[i] - (i > 0 ? lower[i] * c[i - 1] : 0.0);
      c[i] = i + 1 < n ? upper[i] / m : 0.0;
      d[i] = (b[i] - (i > 0 ? lower[i] * d[i - 1] : 0.0)) / m;
    }
    for (std::size_t i = n - 1; i-- > 0;) d[i] -= c[i] * d[i + 1];
    return d;
  }
};

}  // namespace

Rtd residence_time_distribution(const FlowModel& model, const std::vector<double>& fill, int samples) {
  const auto& screw = model.screw();
  const std::size_t n = screw.cells();
  std::vector<double> fwd(n + 1), bwd(n + 1), melt(n);
  model.face_exchange(fill.data(), fwd.data(), bwd.data());
  for (std::size_t i = 0; i < n; ++i) melt[i] = screw.volume_m3[i] * fill[i];
  // u_i: tracer in cell i; it leaves cell i with concentration u_i / melt_i.
  Tridiagonal M{std::vector<double>(n, 0.0), std::vector<double>(n), std::vector<double>(n, 0.0)};
  for (std::size_t i = 0; i < n; ++i) {
    M.diag[i] = -(bwd[i] + fwd[i + 1]) / melt[i];
    if (i > 0) M.lower[i] = fwd[i] / melt[i - 1];
    if (i + 1 < n) M.upper[i] = bwd[i + 1] / melt[i + 1];
  }
  const double out_rate = fwd[n] / melt[n - 1];  // E = out_rate * u_{n-1}
  std::vector<double> u0(n, 0.0);
  u0[0] = 1.0;
  const auto a = M.solve(u0), b = M.solve(a), c = M.solve(b);
  Rtd r;
  r.recovered = -out_rate * a[n - 1];
  r.mean_s = out_rate * b[n - 1] / r.recovered;
  r.variance_s2 = -2.0 * out_rate * c[n - 1] / r.recovered - r.mean_s * r.mean_s;

  CvodeIntegrator cv(
      n, [&M](double, const double* u, double* du) { M.apply(u, du); }, 1e-10, std::vector<double>(n, 1e-12), 1);
  cv.reset(0.0, u0.data());
  const double t_end = r.mean_s + 10.0 * std::sqrt(std::max(r.variance_s2, 0.0));
  for (int k = 0; k <= samples; ++k) {
    const double t = t_end * k / samples;
    if (k > 0) cv.advance(t);
    const double* u = k > 0 ? cv.state() : u0.data();
    double left = 0.0;
    for (std::size_t i = 0; i < n; ++i) left += u[i];
    r.t_s.push_back(t);
    r.E_per_s.push_back(out_rate * u[n - 1]);
    r.F.push_back(1.0 - left);
  }
  return r;
}

}  // namespace tsesim::oned
