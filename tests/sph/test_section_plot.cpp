// Cross-section binning, slab selection and tracer snapshots on synthetic particle sets with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "common/plot.hpp"
#include "sph/diagnostics/section_plot.hpp"
#include "sph/diagnostics/tracer_snapshots.hpp"

using namespace tsesim::diag;
namespace fs = std::filesystem;

namespace {

// n particles uniformly at random in [0, 3 mm) x [−1 mm, 1 mm) x [0, 5 mm), v_z = x, label i % 4.
tsesim::sph::Particles random_particles(std::size_t n) {
  tsesim::sph::Particles p;
  p.resize(n);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(0.0, 3e-3), uy(-1e-3, 1e-3), uz(0.0, 5e-3);
  for (std::size_t i = 0; i < n; ++i) {
    p.x[i] = ux(rng);
    p.y[i] = uy(rng);
    p.z[i] = uz(rng);
    p.vz[i] = p.x[i];
    p.label[i] = static_cast<std::int32_t>(i % 4);
  }
  return p;
}

}  // namespace

TEST(SectionPlot, BinnedMeanOfAFieldVzEqualToXIsTheBinCentreWithinHalfABin) {
  const auto p = random_particles(20000);
  const std::vector<std::size_t> all = [&] {
    std::vector<std::size_t> v(p.size());
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = i;
    return v;
  }();
  const double bin = 1e-4;
  const auto grid = grid_covering(0.0, -1e-3, 3e-3, 1e-3, bin);
  ASSERT_EQ(grid.nx, 30);
  ASSERT_EQ(grid.ny, 20);
  const auto f = bin_section(p.x, p.y, p.vz, all, grid);
  long counted = 0;
  for (int iy = 0; iy < grid.ny; ++iy)
    for (int ix = 0; ix < grid.nx; ++ix) {
      const std::size_t b = static_cast<std::size_t>(ix + grid.nx * iy);
      ASSERT_GT(f.count[b], 0);  // about 33 particles a bin
      // Every particle of the bin lies within half a bin of its centre in x, so their mean does too; a grid
      // shifted by one bin would be off by a whole bin.
      EXPECT_LE(std::abs(f.mean[b] - grid.centre_x(ix)), 0.5 * bin) << "bin " << ix << ", " << iy;
      counted += f.count[b];
    }
  EXPECT_EQ(counted, static_cast<long>(p.size()));
}

TEST(SectionPlot, ParticlesOutsideTheGridAreLeftOutAndEmptyBinsAreNaN) {
  const std::vector<double> x{0.05e-3, 0.25e-3, 5e-3}, y{0.05e-3, 0.05e-3, 0.05e-3}, v{1.0, 2.0, 3.0};
  const std::vector<std::size_t> members{0, 1, 2};
  const auto f = bin_section(x, y, v, members, grid_covering(0.0, 0.0, 0.3e-3, 0.1e-3, 0.1e-3));
  ASSERT_EQ(f.mean.size(), 3u);
  EXPECT_DOUBLE_EQ(f.mean[0], 1.0);
  EXPECT_TRUE(std::isnan(f.mean[1]));
  EXPECT_DOUBLE_EQ(f.mean[2], 2.0);
  EXPECT_EQ(f.count[0] + f.count[1] + f.count[2], 2);
}

TEST(SectionPlot, PeriodicSlabReachesAcrossTheSeam) {
  const Slab s{0.0, 0.2e-3, 5e-3};  // about z = 0 in a 5 mm cell
  EXPECT_TRUE(s.contains(0.1e-3));
  EXPECT_TRUE(s.contains(4.9e-3));   // 0.1 mm from the plane across the seam
  EXPECT_FALSE(s.contains(0.3e-3));
  EXPECT_FALSE(s.contains(4.7e-3));
  const Slab open{0.0, 0.2e-3};  // not periodic: 4.9 mm away
  EXPECT_FALSE(open.contains(4.9e-3));
  EXPECT_TRUE(open.contains(-0.1e-3));
  const std::vector<double> c{-0.3e-3, -0.1e-3, 0.1e-3, 0.3e-3};
  EXPECT_EQ(slab_members(c, open), (std::vector<std::size_t>{1, 2}));
}

TEST(SectionPlot, PlotWritesEveryBinAndTheOutlines) {
  const fs::path dir = fs::temp_directory_path() / "tsesim_test_section_plot";
  fs::remove_all(dir);
  tsesim::RunFolder folder(dir, "test", {"test"});
  const std::vector<double> x{0.05e-3}, y{0.05e-3}, v{0.01};
  const std::vector<std::size_t> members{0};
  const auto f = bin_section(x, y, v, members, grid_covering(0.0, 0.0, 0.3e-3, 0.2e-3, 0.1e-3));
  SectionOutlines o;
  o.barrel = {{-1e-3, -1e-3}, {1e-3, -1e-3}, {1e-3, 1e-3}, {-1e-3, 1e-3}};
  o.screws = {{{0.1e-3, 0.1e-3}, {0.2e-3, 0.1e-3}, {0.2e-3, 0.2e-3}}};
  write_section_plot(folder, "section_vz", f, o, "vz_m_s", "v_z (m/s)", "test");
  std::ifstream csv(dir / "section_vz.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "x_mm,y_mm,vz_m_s,particles");
  std::getline(csv, line);
  EXPECT_EQ(line, "0.050000,0.050000,0.01,1");
  int rows = 0;
  while (std::getline(csv, line))
    if (!line.empty()) ++rows;
  EXPECT_EQ(rows, 5);  // 3 x 2 bins, the first read above
  EXPECT_TRUE(fs::exists(dir / "section_vz_outlines.csv"));
  if (tsesim::gnuplot_available()) {
    EXPECT_TRUE(fs::exists(dir / "section_vz.png"));
  }
  fs::remove_all(dir);
}

TEST(TracerSnapshots, SnapshotKeepsExactlyTheSlabParticlesWithTheirCodes) {
  const auto p = random_particles(5000);
  const SnapshotSlabs slabs{{2.5e-3, 0.15e-3, 5e-3}, {0.0, 0.15e-3}};
  const auto s = take_snapshot(p, slabs, 0.5, 0.49, 0.2);
  std::size_t cross = 0, axial = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    cross += std::abs(p.z[i] - 2.5e-3) < 0.15e-3;
    axial += std::abs(p.y[i]) < 0.15e-3;
  }
  ASSERT_GT(cross, 100u);  // 6 % of the particles expected in each slab
  ASSERT_GT(axial, 100u);
  ASSERT_EQ(s.x.size(), cross + axial);
  ASSERT_EQ(s.code.size(), s.x.size());
  std::size_t seen_cross = 0;
  for (std::size_t j = 0; j < s.x.size(); ++j) {
    if (s.slab[j] == 0) {
      ++seen_cross;
      EXPECT_LT(std::abs(s.z[j] - 2.5e-3), 0.15e-3);
    } else {
      EXPECT_LT(std::abs(s.y[j]), 0.15e-3);
    }
    EXPECT_GE(s.code[j], 0);
    EXPECT_LT(s.code[j], 4);
  }
  EXPECT_EQ(seen_cross, cross);
  EXPECT_DOUBLE_EQ(s.N_wanted, 0.5);
  EXPECT_EQ(snapshot_tag(s), "N0.5");
}

TEST(TracerSnapshots, SnapshotterTakesTheSampleNearestEachWantedNAndSkipsThoseNotReached) {
  const auto p = random_particles(100);
  TracerSnapshotter snap({0.0, 0.5, 1.0, 2.0, 5.0}, {{2.5e-3, 0.15e-3, 5e-3}, {0.0, 0.15e-3}}, 0.05);
  // Samples every 0.05 rev as a run accumulates them (round-off puts some just below the wanted N), up to 1.2.
  double N = 0.0;
  while (N < 1.2) {
    snap.sample(p, N, N);
    N += 0.05;
  }
  const auto& taken = snap.snapshots();
  ASSERT_EQ(taken.size(), 3u);
  const double wanted[3] = {0.0, 0.5, 1.0};
  for (int k = 0; k < 3; ++k) {
    EXPECT_DOUBLE_EQ(taken[k].N_wanted, wanted[k]);
    EXPECT_LE(std::abs(taken[k].N - wanted[k]), 0.025 + 1e-12);
  }
}

TEST(TracerSnapshots, SpeciesFollowFromTheQuarterCode) {
  // code = 2 × axial + cross (element_run.cpp set_tracers).
  for (int axial = 0; axial < 2; ++axial)
    for (int cross = 0; cross < 2; ++cross) {
      const int code = 2 * axial + cross;
      EXPECT_EQ(tracer_species(TracerKind::axial, code), axial);
      EXPECT_EQ(tracer_species(TracerKind::cross, code), cross);
      EXPECT_EQ(tracer_species(TracerKind::quarter, code), code);
    }
}
