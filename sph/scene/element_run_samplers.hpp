#pragma once
// What an element run samples from the particles besides V* and P*: the tracers' segregation in a mixing run and the
// mid cross-section for the time-averaged fields.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "sph/diagnostics/section_average.hpp"
#include "sph/diagnostics/segregation.hpp"
#include "sph/scene/element_run.hpp"

namespace tsesim::sph {

// Tracer labels as one code per particle: 2 × axial + cross, the quarter label, from which axial (code / 2) and
// cross (code % 2) follow. One label array thus carries all three kinds.
void set_tracers(Simulation& sim, const ElementScene& scene, const geometry::ElementGeometry& g);

class SegregationSampler {
 public:
  SegregationSampler(const ElementScene& scene, const geometry::ElementGeometry& g, const ElementRunControl& c);

  const diag::BoxRule& rule() const { return rule_; }

  // S needs two boxes at least; boxes that a wall cuts or that hold too few or too many particles are left out, so
  // that a box too big for the channel would give a NaN series to the end of the run. Refused before any step.
  void require_usable_boxes(const Simulation& sim, const std::string& element, double box_m, double dx);

  // S of each tracer kind, in kTracerKinds order.
  std::array<diag::Segregation, 3> sample(const Simulation& sim);

 private:
  diag::BoxLattice lattice_;
  diag::BoxRule rule_;
  std::array<std::vector<std::uint8_t>, 3> labels_;
};

// Samples the mid cross-section for the time-averaged fields: on the plane where the screws' section stands as the
// mid plane's did at the run's start, so that the samples of a settled flow see one steady field.
class SectionSampler {
 public:
  SectionSampler(const ElementScene& scene, const geometry::ElementGeometry& g, double t_reference);

  double reference_time() const { return t_ref_; }
  double reference_plane() const { return z0_; }

  // Adds the slab's particles to `acc` at the run's time t when some plane matches.
  void sample(const Simulation& sim, double t, diag::SectionAccumulator& acc) const;

 private:
  const geometry::ElementWalls& walls_;
  double z0_, t_ref_, cell_, dx_, step_, max_turn_;
};

}  // namespace tsesim::sph
