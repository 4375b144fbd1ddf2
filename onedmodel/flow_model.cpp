#include "onedmodel/flow_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tsesim::oned {

MeltState representative_melt_state(const Machine& m, double speed_rev_s) {
  return {std::numbers::pi * m.bore_m * speed_rev_s / m.channel_depth_m(), 0.0};
}

FlowModel::FlowModel(const Screw& screw, Material material, Die die, double compressibility_per_Pa)
    : screw_(screw),
      material_(std::move(material)),
      die_(std::move(die)),
      kappa_(compressibility_per_Pa),
      drag_(screw.cells() + 1, 0.0),
      conductance_(screw.cells() + 1, 0.0) {}

void FlowModel::set_operating_point(const OperatingPoint& op) {
  op_ = op;
  const double D = screw_.machine.bore_m;
  const double nD3 = op.speed_rev_s * D * D * D, D4 = D * D * D * D;
  eta_ = material_.viscosity->viscosity_Pa_s(representative_melt_state(screw_.machine, op.speed_rev_s));
  // A half cell of length l obeys Vdot = a n D^3 - (g D^4/(η l)) Δp: resistance R = η l/(g D^4). In series
  // the flow is (Σ a n D^3 R - Δp) / Σ R.
  const auto half = [&](std::size_t i, double& resistance, double& drag_times_r) {
    const auto& ch = screw_.spec_of_cell(i).ch;
    resistance = eta_ * 0.5 * screw_.dz_m[i] / (ch.conductance_number() * D4);
    drag_times_r = ch.drag_number() * nD3 * resistance;
  };
  const std::size_t n = cells();
  for (std::size_t j = 1; j <= n; ++j) {
    double rl, dl, rr = 0.0, dr = 0.0;
    half(j - 1, rl, dl);
    if (j < n)
      half(j, rr, dr);
    else
      rr = die_.K_per_m3 * eta_;  // the die: no drag, pressure falls to ambient behind it
    conductance_[j] = 1.0 / (rl + rr);
    drag_[j] = (dl + dr) * conductance_[j];
  }
}

void FlowModel::face_parts(const double* fill, std::size_t j, double& drag, double& pressure_flow) const {
  const std::size_t n = cells();
  const double fl = fill[j - 1], fr = j < n ? fill[j] : 0.0;
  // The drag takes melt from the cell it conveys out of; behind the die there is none to pull back.
  drag = drag_[j] * drag_factor(drag_[j] >= 0.0 ? fl : fr);
  pressure_flow = conductance_[j] * (pressure(fl) - (j < n ? pressure(fr) : 0.0));
}

void FlowModel::face_flows(const double* fill, double* flow) const {
  flow[0] = feed_volume_rate();
  for (std::size_t j = 1; j <= cells(); ++j) {
    double d, p;
    face_parts(fill, j, d, p);
    flow[j] = d + p;
  }
}

void FlowModel::face_exchange(const double* fill, double* forward, double* backward) const {
  forward[0] = feed_volume_rate();
  backward[0] = 0.0;
  for (std::size_t j = 1; j <= cells(); ++j) {
    double d, p;
    face_parts(fill, j, d, p);
    forward[j] = std::max(d, 0.0) + std::max(p, 0.0);
    backward[j] = std::max(-d, 0.0) + std::max(-p, 0.0);
  }
}

void FlowModel::fill_rate(const double* fill, double* rate, double* flow) const {
  face_flows(fill, flow);
  for (std::size_t i = 0; i < cells(); ++i) rate[i] = (flow[i] - flow[i + 1]) / screw_.volume_m3[i];
}

double FlowModel::die_pressure(const double* fill) const {
  double d, p;
  face_parts(fill, cells(), d, p);
  return die_.K_per_m3 * eta_ * (d + p);
}

}  // namespace tsesim::oned
