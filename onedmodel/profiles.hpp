#pragma once
// What a steady state means for the process: axial profiles, power and specific mechanical energy, the
// filled zones and what they stand in front of, and the mixedness along the screw.
#include <string>
#include <vector>

#include "onedmodel/flow_model.hpp"

namespace tsesim::oned {

// Segregation S = exp(-Σ k_e N_e) along the screw for one kind of segregation exponent (k_cross, ...),
// N_e = revolutions the melt spends in cell e (its residence time, hold-up / throughput, times n). The
// exponents were fitted in full elements; using them per revolution also where the screw is starved is
// this model's assumption.
struct MixingProfile {
  std::string kind;
  std::vector<double> segregation;  // per cell, at the cell's downstream end
};

// A kind of mixing rate that the profiles leave out, and the elements of the screw (each named once) that lack it.
struct MixingGap {
  std::string kind;
  std::vector<std::string> lacking;
};

struct SteadyProfiles {
  std::vector<double> fill, pressure_Pa, throughput_m3_s, power_W_per_m;  // per cell
  // Per face (N + 1, feed to die): the pressure there from the full half cell beside it. The highest pressure
  // of a filled zone stands at an element boundary, a face, not at a cell centre.
  std::vector<double> face_pressure_Pa;
  double peak_pressure_Pa = 0.0;  // over cells and faces
  double throughput_kg_s = 0.0;
  double power_W = 0.0;
  double sme_J_per_kg = 0.0;
  double holdup_kg = 0.0;
  double mean_residence_s = 0.0;  // hold-up / throughput
  double die_pressure_Pa = 0.0;
  double max_imbalance = 0.0;     // max over cells of |net volume rate| / throughput
  std::vector<double> filled_length_m;  // per element: its full cells (f > 1) and the front of a filled zone
  std::vector<double> power_per_element_W;
  std::vector<MixingProfile> mixing;
  std::vector<MixingGap> mixing_skipped;  // kinds some element lacks
};

// Power per length as FlowModel::power_W_per_m gives it, each cell at its fill and throughput.
SteadyProfiles evaluate_profiles(const FlowModel& model, const std::vector<double>& fill);

}  // namespace tsesim::oned
