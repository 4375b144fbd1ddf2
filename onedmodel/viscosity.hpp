#pragma once
// Melt viscosity behind an interface, so that a temperature- and shear-rate-dependent law (Carreau, Cross-WLF)
// can replace the Newtonian one without touching the flow model. The model asks once per element and
// operating point, at the element's representative shear rate; it never calls this in the RHS.
#include <memory>

#include <nlohmann/json.hpp>

namespace tsesim::oned {

struct MeltState {
  double shear_rate_per_s = 0.0;
  double temperature_K = 0.0;  // 0 while no energy equation exists; a temperature law must demand it
};

class ViscosityLaw {
 public:
  virtual ~ViscosityLaw() = default;
  virtual double viscosity_Pa_s(const MeltState& s) const = 0;
  // What run.json and summary.json record about the law.
  virtual nlohmann::json describe() const = 0;
};

class NewtonianViscosity final : public ViscosityLaw {
 public:
  explicit NewtonianViscosity(double eta_Pa_s) : eta_(eta_Pa_s) {}
  double viscosity_Pa_s(const MeltState&) const override { return eta_; }
  nlohmann::json describe() const override { return {{"law", "newtonian"}, {"viscosity_Pa_s", eta_}}; }

 private:
  double eta_;
};

}  // namespace tsesim::oned
