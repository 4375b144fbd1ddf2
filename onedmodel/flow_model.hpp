#pragma once
// The 1-D flow model (DESIGN.md §8). State: the fill f of every cell, melt volume at reference density over
// free volume. A cell with f <= 1 is partially filled and carries no pressure; a fuller one is compressed,
// p = (f - 1)/κ. Between neighbouring cells the element characteristics give the volume flow
//     Vdot = drag * min(f_upwind, 1) - c * (p_right - p_left),
// where the two half cells are in series (their flow resistances add), so a face between different elements
// honours both characteristics exactly when both are full. A filled zone's ends are resolved to about one cell. A partially filled cell thus conveys f A1 n D^3 at most and a full
// zone carries the pressure its characteristic gives for the local throughput. The die is one more
// resistance in series with the last half cell: Δp = K η Vdot.
#include <algorithm>
#include <cstddef>
#include <vector>

#include "onedmodel/die.hpp"
#include "onedmodel/screw.hpp"
#include "onedmodel/screw_config.hpp"

namespace tsesim::oned {

// The melt state at which an element's viscosity is evaluated: the Couette shear rate π D n / H of the
// channel depth H = Do - a.
MeltState representative_melt_state(const Machine& m, double speed_rev_s);

class FlowModel {
 public:
  FlowModel(const Screw& screw, Material material, Die die, double compressibility_per_Pa);

  void set_operating_point(const OperatingPoint& op);
  const OperatingPoint& operating_point() const { return op_; }
  const Screw& screw() const { return screw_; }
  const Material& material() const { return material_; }
  const Die& die() const { return die_; }
  std::size_t cells() const { return screw_.cells(); }

  double feed_volume_rate() const { return op_.feed_kg_s / material_.density_kg_m3; }
  double pressure(double fill) const { return fill > 1.0 ? (fill - 1.0) / kappa_ : 0.0; }
  static double drag_factor(double fill) { return std::clamp(fill, 0.0, 1.0); }
  double viscosity() const { return eta_; }

  // Volume flows at the N + 1 faces (0: feed, N: die) for the fills of the N cells.
  void face_flows(const double* fill, double* flow) const;
  // The same split into what crosses each face forwards and backwards (both >= 0, forward - backward =
  // net): drag and pressure flow may point opposite ways, which is the back-mixing of a filled zone.
  void face_exchange(const double* fill, double* forward, double* backward) const;
  // dfill/dt of every cell; `flow` is scratch of N + 1 entries.
  void fill_rate(const double* fill, double* rate, double* flow) const;
  // Pressure in front of the die, K η Vdot_die.
  double die_pressure(const double* fill) const;

 private:
  // Face j's flow parts: drag with its upwind fill and pressure flow.
  void face_parts(const double* fill, std::size_t j, double& drag, double& pressure_flow) const;

  const Screw& screw_;
  Material material_;
  Die die_;
  double kappa_;
  OperatingPoint op_;
  double eta_ = 0.0;
  // Per face 0..N (face 0 unused): drag flow at full fill (m^3/s) and conductance (m^3/(s Pa)).
  std::vector<double> drag_, conductance_;
};

}  // namespace tsesim::oned
