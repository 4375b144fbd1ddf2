#include <gtest/gtest.h>

#include <vector>

#include "common/errors.hpp"
#include "sph/diagnostics/tracers.hpp"

using namespace tsesim::diag;

TEST(DiagnosticsTracers, LabelsSplitTheCellAlongZAndBetweenTheScrews) {
  // a = 14.8 mm: the cut between the screws is x = 7.4 mm; the cell is 5 mm long from z = -1 mm.
  const TracerCell cell{-1e-3, 4e-3, 14.8e-3};
  const std::vector<double> x{-5e-3, 7.3e-3, 7.4e-3, 20e-3, 0.0, 10e-3};
  const std::vector<double> z{0.0, 1.4e-3, 1.5e-3, 3.9e-3, -1e-3, 1.6e-3};
  EXPECT_EQ(tracer_labels(TracerKind::axial, x, z, cell), (std::vector<std::uint8_t>{0, 0, 1, 1, 0, 1}));
  EXPECT_EQ(tracer_labels(TracerKind::cross, x, z, cell), (std::vector<std::uint8_t>{0, 0, 1, 1, 0, 1}));
  // Quarter = 2 axial + cross, so axial and cross disagree somewhere to tell the four apart.
  const std::vector<double> x2{0.0, 10e-3, 0.0, 10e-3};
  const std::vector<double> z2{0.0, 0.0, 3e-3, 3e-3};
  EXPECT_EQ(tracer_labels(TracerKind::quarter, x2, z2, cell), (std::vector<std::uint8_t>{0, 1, 2, 3}));
}

TEST(DiagnosticsTracers, NamesAndSpecies) {
  for (auto k : {TracerKind::axial, TracerKind::cross, TracerKind::quarter})
    EXPECT_EQ(parse_tracer_kind(tracer_name(k)), k);
  EXPECT_EQ(species_count(TracerKind::axial), 2);
  EXPECT_EQ(species_count(TracerKind::quarter), 4);
  EXPECT_THROW(parse_tracer_kind("radial"), tsesim::InputError);
  const std::vector<double> x{0.0}, z{0.0, 1.0};
  EXPECT_THROW(tracer_labels(TracerKind::axial, x, z, {0, 1, 1}), tsesim::InputError);
}
