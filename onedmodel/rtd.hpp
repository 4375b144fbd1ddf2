#pragma once
// Residence time distribution of a tracer pulse at the feed, carried through the cells by the steady flow.
// Every cell is well mixed; at every face the drag and pressure flows are counted separately, so what a
// filled zone carries backwards (pressure back-flow against the drag) mixes the tracer axially. The
// system du/dt = M u is linear: its moments are exact, ∫ t^k E dt = (-1)^(k+1) k! q^T M^-(k+1) u0, and the
// curve E(t) comes from integrating it with CVODE.
#include <vector>

#include "onedmodel/flow_model.hpp"

namespace tsesim::oned {

struct Rtd {
  double mean_s = 0.0;         // from the moments
  double variance_s2 = 0.0;
  double recovered = 0.0;      // ∫ E dt from the moments, 1 up to round-off
  std::vector<double> t_s, E_per_s, F;  // the curve and its integral
};

// `samples` points of the curve from 0 to mean + 10 standard deviations.
Rtd residence_time_distribution(const FlowModel& model, const std::vector<double>& fill, int samples = 400);

}  // namespace tsesim::oned
