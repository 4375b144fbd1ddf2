#include "sph/scene/element_run_samplers.hpp"

#include <cmath>

#include <fmt/format.h>

#include "common/errors.hpp"
#include "sph/diagnostics/box_cut.hpp"
#include "sph/diagnostics/tracers.hpp"

namespace tsesim::sph {

namespace {

// The mid cross-section of the cell; in a kneading block the middle of the disc there, away from the disc faces.
double section_reference_plane(const ElementScene& scene, const geometry::ElementGeometry& g) {
  const double mid = 0.5 * scene.cell_length;
  if (g.element().type == geometry::ElementType::conveying) return mid;
  const double w = g.element().disc_width;
  return (std::floor(mid / w) + 0.5) * w;
}

}  // namespace

void set_tracers(Simulation& sim, const ElementScene& scene, const geometry::ElementGeometry& g) {
  const auto& p = sim.particles();
  const diag::TracerCell cell{0.0, scene.cell_length, g.machine().centerline_distance};
  const auto quarter = diag::tracer_labels(diag::TracerKind::quarter, p.x, p.z, cell);
  auto& label = sim.labels();
  for (std::size_t i = 0; i < quarter.size(); ++i) label[i] = quarter[i];
}

SegregationSampler::SegregationSampler(const ElementScene& scene, const geometry::ElementGeometry& g,
                                       const ElementRunControl& c)
    // Faces on the tracers' cuts (x = a/2, z = 0 and, where the box divides it, z = L/2) and on the plane y = 0:
    // every box is pure when the tracers are set, and the left and right screws see mirror-image boxes.
    : lattice_(diag::anchored_lattice(scene.setup.box.lo, scene.setup.box.hi, c.box_m,
                                      {0.5 * g.machine().centerline_distance, 0.0, 0.0})),
      rule_(diag::box_rule_for_spacing(c.box_m, scene.dx, c.box_tolerance)) {}

void SegregationSampler::require_usable_boxes(const Simulation& sim, const std::string& element, double box_m,
                                              double dx) {
  const auto census = sample(sim)[0].boxes;
  if (census.accepted >= 2) return;
  throw InputError(fmt::format(
      "element {}: {} of the {} segregation sample boxes of {:g} mm (--box-mm) fit the fluid at the start (cut by a "
      "wall {}, empty {}, too few particles {}, too many {}; {}), and S needs two; give a smaller --box-mm, about "
      "3 dx = {:.3g} mm, or a finer --dx-mm",
      element, census.accepted, census.total, box_m * 1e3, census.cut_by_wall, census.empty, census.too_few,
      census.too_many, diag::describe(rule_, box_m), 3.0 * dx * 1e3));
}

std::array<diag::Segregation, 3> SegregationSampler::sample(const Simulation& sim) {
  const auto& p = sim.particles();
  const std::size_t n = p.size();
  for (auto& l : labels_) l.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto code = static_cast<std::uint8_t>(p.label[i]);
    labels_[0][i] = code / 2;
    labels_[1][i] = code % 2;
    labels_[2][i] = code;
  }
  const diag::BoxCutTest cut = diag::wall_cut_test(sim.setup().walls, sim.time());
  std::array<diag::Segregation, 3> out;
  const int species[3] = {2, 2, 4};
  for (int k = 0; k < 3; ++k) out[k] = diag::segregation(p.x, p.y, p.z, labels_[k], species[k], lattice_, rule_, cut);
  return out;
}

SectionSampler::SectionSampler(const ElementScene& scene, const geometry::ElementGeometry& g, double t_reference)
    : walls_(scene.walls),
      z0_(section_reference_plane(scene, g)),
      t_ref_(t_reference),
      cell_(scene.cell_length),
      dx_(scene.dx),
      // A helical screw matches on some plane at every moment: planes an eighth of a spacing apart find it within
      // a small turn. A kneading block matches only on the planes where the mid plane sits in its disc.
      step_(g.element().type == geometry::ElementType::conveying ? scene.dx / 8.0 : g.element().disc_width),
      // The outline may stand one bin from its reference at the tips, no more.
      max_turn_(scene.dx / walls_.screw1->profile().tip_radius()) {}

void SectionSampler::sample(const Simulation& sim, double t, diag::SectionAccumulator& acc) const {
  const auto z = diag::matching_plane(*walls_.screw1, z0_, t_ref_, sim.time(), cell_, step_, max_turn_);
  if (!z) return;
  const auto& p = sim.particles();
  acc.add(t, p.x, p.y, p.vx, p.vy, p.vz, p.p, diag::slab_members(p.z, {*z, dx_, cell_}));
}

}  // namespace tsesim::sph
