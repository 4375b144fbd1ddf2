#include "sph/diagnostics/tracer_snapshots.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "common/errors.hpp"
#include "common/plot.hpp"

namespace tsesim::diag {

namespace {

constexpr std::array<TracerKind, 3> kKinds{TracerKind::axial, TracerKind::cross, TracerKind::quarter};

// Species names in label order (tracers.hpp: axial 0 below the middle of the cell, cross 0 left of x = a/2).
std::vector<std::string> species_names(TracerKind kind) {
  switch (kind) {
    case TracerKind::axial: return {"z < L/2", "z > L/2"};
    case TracerKind::cross: return {"x < a/2", "x > a/2"};
    case TracerKind::quarter: return {"z < L/2, x < a/2", "z < L/2, x > a/2", "z > L/2, x < a/2", "z > L/2, x > a/2"};
  }
  return {};
}

constexpr std::array<const char*, 4> kSpeciesColours{"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728"};

// One panel's plot elements: the particles of `slab` (CSV column 1) at columns (u, v), one element per species.
std::string species_points(const std::string& csv, int slab, int u, int v, TracerKind kind, int species_column) {
  const auto names = species_names(kind);
  std::string out;
  for (std::size_t s = 0; s < names.size(); ++s)
    out += fmt::format("{}'{}' skip 1 u ($1 == {} && ${} == {} ? ${} : 1/0):{} w p pt 7 ps 0.35 lc rgb '{}' t '{}'",
                       s == 0 ? "" : ", ", csv, slab, species_column, s, u, v, kSpeciesColours[s], names[s]);
  return out;
}

// The two panels of a snapshot, the cross-section above the axial slab, drawn on one scale (the same pixels per
// mm in both and along both axes), so that their x axes line up and neither view is distorted.
struct TwoPanelLayout {
  int width, height;                        // [px]
  std::string cross_margins, axial_margins;  // gnuplot commands that place each panel
};

TwoPanelLayout two_panel_layout(double x_span_mm, double y_span_mm, double z_span_mm) {
  // Pixels: the plot area's left edge and width, and what the titles, tics and labels need around the panels.
  constexpr int kWidth = 1100, kLeft = 90, kPlotWidth = 760, kTop = 80, kGap = 110, kBottom = 60;
  const double px_per_mm = kPlotWidth / x_span_mm;
  const int h_cross = static_cast<int>(std::lround(px_per_mm * y_span_mm));
  const int h_axial = static_cast<int>(std::lround(px_per_mm * z_span_mm));
  const int height = kTop + h_cross + kGap + h_axial + kBottom;
  const auto margins = [&](int top_px, int bottom_px) {
    return fmt::format(
        "set lmargin at screen {:.5f}\nset rmargin at screen {:.5f}\nset tmargin at screen {:.5f}\n"
        "set bmargin at screen {:.5f}\n",
        double(kLeft) / kWidth, double(kLeft + kPlotWidth) / kWidth, 1.0 - double(top_px) / height,
        1.0 - double(bottom_px) / height);
  };
  return {kWidth, height, margins(kTop, kTop + h_cross), margins(kTop + h_cross + kGap, height - kBottom)};
}

}  // namespace

int tracer_species(TracerKind kind, std::int32_t code) {
  switch (kind) {
    case TracerKind::axial: return code / 2;
    case TracerKind::cross: return code % 2;
    case TracerKind::quarter: return code;
  }
  return code;
}

TracerSnapshot take_snapshot(const sph::Particles& p, const SnapshotSlabs& slabs, double N_wanted, double N, double t) {
  TracerSnapshot s{N_wanted, N, t, slabs, {}, {}, {}, {}, {}};
  const auto add = [&](std::span<const double> coordinate, const Slab& slab, std::uint8_t which) {
    for (const std::size_t i : slab_members(coordinate, slab)) {
      s.x.push_back(p.x[i]);
      s.y.push_back(p.y[i]);
      s.z.push_back(p.z[i]);
      s.code.push_back(p.label[i]);
      s.slab.push_back(which);
    }
  };
  add(p.z, slabs.cross, 0);
  add(p.y, slabs.axial, 1);
  return s;
}

TracerSnapshotter::TracerSnapshotter(std::vector<double> wanted_N, SnapshotSlabs slabs, double sample_interval_N)
    : wanted_(std::move(wanted_N)), slabs_(slabs), tolerance_(0.5 * sample_interval_N) {
  std::sort(wanted_.begin(), wanted_.end());
}

void TracerSnapshotter::sample(const sph::Particles& p, double N, double t) {
  // Samples fall every interval, so the first one past N_k − interval/2 is the nearest to N_k.
  while (next_ < wanted_.size() && N >= wanted_[next_] - tolerance_) {
    taken_.push_back(take_snapshot(p, slabs_, wanted_[next_], N, t));
    ++next_;
  }
}

void TracerSnapshotter::resume(std::vector<TracerSnapshot> taken) {
  if (taken.size() > wanted_.size()) throw std::logic_error("TracerSnapshotter::resume: more snapshots than wanted");
  taken_ = std::move(taken);
  next_ = taken_.size();
  for (auto& s : taken_) s.slabs = slabs_;
}

std::string snapshot_tag(const TracerSnapshot& s) { return fmt::format("N{:g}", s.N_wanted); }

void write_tracer_snapshots(RunFolder& folder, const std::vector<TracerSnapshot>& snapshots,
                            const geometry::ElementWalls& walls) {
  for (const auto& s : snapshots) {
    const std::string tag = snapshot_tag(s);
    const std::string csv_stem = "tracer_" + tag;
    std::string csv = "slab,x_mm,y_mm,z_mm,axial,cross,quarter\n";
    for (std::size_t i = 0; i < s.x.size(); ++i)
      csv += fmt::format("{},{:.5f},{:.5f},{:.5f},{},{},{}\n", s.slab[i], 1e3 * s.x[i], 1e3 * s.y[i], 1e3 * s.z[i],
                         tracer_species(TracerKind::axial, s.code[i]), tracer_species(TracerKind::cross, s.code[i]),
                         tracer_species(TracerKind::quarter, s.code[i]));
    folder.write_text(csv_stem + ".csv", csv);
    const auto outlines = element_section_outlines(walls, s.slabs.cross.position, s.t);
    const std::string outline_stem = csv_stem + "_outlines";
    write_section_outlines(folder, outline_stem, outlines);
    const auto [x_lo, x_hi] = std::minmax_element(outlines.barrel.begin(), outlines.barrel.end(),
                                                  [](const Vec2& a, const Vec2& b) { return a.x() < b.x(); });
    const auto [y_lo, y_hi] = std::minmax_element(outlines.barrel.begin(), outlines.barrel.end(),
                                                  [](const Vec2& a, const Vec2& b) { return a.y() < b.y(); });
    const double L = s.slabs.cross.period;  // the cell length
    const auto layout = two_panel_layout(1e3 * (x_hi->x() - x_lo->x()), 1e3 * (y_hi->y() - y_lo->y()), 1e3 * L);

    for (std::size_t k = 0; k < kKinds.size(); ++k) {
      const TracerKind kind = kKinds[k];
      const int column = 5 + static_cast<int>(k);  // axial, cross, quarter after slab, x, y, z
      const std::string script = fmt::format(
          "set datafile separator ','\nset multiplot title '{0} tracer at N = {1:.3g} rev after the tracers were "
          "set (t = {2:.4g} s)'\nset xrange [{3:.4f}:{4:.4f}]\nset key outside right top\nset xlabel 'x (mm)'\n"
          "{5}set ylabel 'y (mm)'\nset yrange [{6:.4f}:{7:.4f}]\nset title 'cross-section: |z - {8:.3g} mm| < {9:.3g} mm'\n"
          "plot {10}{11}\n"
          "{12}set ylabel 'z (mm)'\nset yrange [0:{13:.4f}]\nset title 'axial slab: |y| < {14:.3g} mm'\n"
          "plot {15}\nunset multiplot\n",
          tracer_name(kind), s.N, s.t, 1e3 * x_lo->x(), 1e3 * x_hi->x(), layout.cross_margins, 1e3 * y_lo->y(),
          1e3 * y_hi->y(), 1e3 * s.slabs.cross.position, 1e3 * s.slabs.cross.half_thickness,
          species_points(csv_stem + ".csv", 0, 2, 3, kind, column), section_outline_plot(outline_stem, outlines),
          layout.axial_margins, 1e3 * L, 1e3 * s.slabs.axial.half_thickness,
          species_points(csv_stem + ".csv", 1, 2, 4, kind, column));
      render_plot(folder, fmt::format("tracer_{}_{}", tracer_name(kind), tag), script, layout.width, layout.height);
    }
  }
}

}  // namespace tsesim::diag
