#pragma once
// CVODE (BDF, Newton, banded Jacobian by difference quotients) behind a small RAII class.
//
// Why CVODE and not IDA: the switch between partially filled and full cells is carried by a physical melt
// compressibility, so every state has an explicit rate and the system is an ODE. It is very stiff (a full
// cell relaxes its pressure in microseconds to milliseconds, the screw fills in seconds to minutes), which
// is what BDF with Newton iterations is for; each cell couples only to its neighbours, so the Jacobian is
// tridiagonal and a band solver keeps a step O(N). IDA would need consistent initial conditions at every
// change of state of a cell and buys nothing here.
#include <cstddef>
#include <functional>
#include <memory>
#include <vector>

namespace tsesim::oned {

class CvodeIntegrator {
 public:
  using Rhs = std::function<void(double t, const double* y, double* ydot)>;

  // `half_bandwidth`: how far from the diagonal the Jacobian reaches (1 for neighbour coupling).
  CvodeIntegrator(std::size_t n, Rhs rhs, double rtol, const std::vector<double>& atol, std::size_t half_bandwidth);
  ~CvodeIntegrator();
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  // Restarts from y0 at t0 (after a change of the right-hand side, e.g. a step in the operating point).
  void reset(double t0, const double* y0);
  // Makes the integrator step exactly onto t_stop and not beyond (set after reset(), before a change of the
  // right-hand side such as a step in the operating point).
  void stop_at(double t_stop);
  // Integrates to t_out, interpolating from steps that may reach beyond it. Throws UnstableRunError with
  // CVODE's diagnosis when it cannot.
  void advance(double t_out);

  const double* state() const;
  long steps() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tsesim::oned
