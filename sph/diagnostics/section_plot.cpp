#include "sph/diagnostics/section_plot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "common/errors.hpp"
#include "common/plot.hpp"
#include "sph/geometry/surface_mesh.hpp"

namespace tsesim::diag {

namespace {
// Points per half flight of a screw outline and on the barrel: fine enough that the drawn polygon lies within
// a few micrometres of the true profile, far below a bin.
constexpr int kScrewPointsPerWedge = 60;
constexpr int kBarrelPoints = 720;
}  // namespace

bool Slab::contains(double c) const {
  double d = std::abs(c - position);
  if (period > 0.0) {
    d = std::fmod(d, period);
    d = std::min(d, period - d);
  }
  return d < half_thickness;
}

std::vector<std::size_t> slab_members(std::span<const double> coordinate, const Slab& slab) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < coordinate.size(); ++i)
    if (slab.contains(coordinate[i])) out.push_back(i);
  return out;
}

SectionGrid grid_covering(double x_lo, double y_lo, double x_hi, double y_hi, double bin) {
  if (!(bin > 0.0) || !(x_hi > x_lo) || !(y_hi > y_lo))
    throw InputError(fmt::format("section grid: expected bin > 0 and a non-empty box, got bin {} over [{}, {}] x [{}, {}]",
                                 bin, x_lo, x_hi, y_lo, y_hi));
  // A box that holds a whole number of bins up to round-off gets that number, not one more.
  const auto bins = [&](double extent) { return static_cast<int>(std::ceil(extent / bin * (1.0 - 1e-12))); };
  return {x_lo, y_lo, bin, bins(x_hi - x_lo), bins(y_hi - y_lo)};
}

SectionField bin_section(std::span<const double> x, std::span<const double> y, std::span<const double> value,
                         std::span<const std::size_t> members, const SectionGrid& grid) {
  if (x.size() != y.size() || x.size() != value.size())
    throw InputError(fmt::format("section: {} x, {} y and {} values", x.size(), y.size(), value.size()));
  const std::size_t bins = static_cast<std::size_t>(grid.nx) * static_cast<std::size_t>(grid.ny);
  SectionField f{grid, std::vector<double>(bins, 0.0), std::vector<int>(bins, 0)};
  for (const std::size_t i : members) {
    const double fx = std::floor((x[i] - grid.x_min) / grid.bin), fy = std::floor((y[i] - grid.y_min) / grid.bin);
    if (fx < 0 || fy < 0 || fx >= grid.nx || fy >= grid.ny) continue;
    const std::size_t b = static_cast<std::size_t>(fx) + static_cast<std::size_t>(grid.nx) * static_cast<std::size_t>(fy);
    f.mean[b] += value[i];
    ++f.count[b];
  }
  for (std::size_t b = 0; b < bins; ++b)
    f.mean[b] = f.count[b] > 0 ? f.mean[b] / f.count[b] : std::numeric_limits<double>::quiet_NaN();
  return f;
}

SectionOutlines element_section_outlines(const geometry::ElementWalls& walls, double z, double t) {
  SectionOutlines o;
  o.barrel = walls.barrel->bore().outline(kBarrelPoints);
  for (const auto* screw : {walls.screw1.get(), walls.screw2.get()}) {
    // section_outline turns the screws from their position at t = 0; at time t they have turned by this much.
    const double turn = screw->section_angle(z, t) - screw->section_angle(z, 0.0);
    o.screws.push_back(geometry::section_outline(*screw, z, turn, kScrewPointsPerWedge));
  }
  return o;
}

void write_section_outlines(RunFolder& folder, const std::string& stem, const SectionOutlines& outlines) {
  std::string csv = "# x_mm,y_mm; closed outlines, one data block each: barrel, screw 1, screw 2\n";
  const auto block = [&](const std::vector<Vec2>& ring) {
    for (std::size_t i = 0; i <= ring.size(); ++i) {
      const Vec2& p = ring[i % ring.size()];
      csv += fmt::format("{:.6f},{:.6f}\n", 1e3 * p.x(), 1e3 * p.y());
    }
    csv += "\n\n";
  };
  block(outlines.barrel);
  for (const auto& s : outlines.screws) block(s);
  folder.write_text(stem + ".csv", csv);
}

std::string section_outline_plot(const std::string& stem, const SectionOutlines& outlines) {
  std::string out;
  for (std::size_t k = 1; k <= outlines.screws.size(); ++k)
    out += fmt::format(", '{}.csv' index {} w filledcurves closed fc rgb '#7f7f7f' notitle", stem, k);
  for (std::size_t k = 0; k <= outlines.screws.size(); ++k)
    out += fmt::format(", '{}.csv' index {} w l lc rgb 'black' lw 1.5 notitle", stem, k);
  return out;
}

void write_section_plot(RunFolder& folder, const std::string& stem, const SectionField& field,
                        const SectionOutlines& outlines, const std::string& column, const std::string& label,
                        const std::string& title) {
  const SectionGrid& g = field.grid;
  // Scan order for gnuplot's `with image`: x fastest, one blank line after each row of bins.
  std::string csv = fmt::format("x_mm,y_mm,{},particles\n", column);
  std::vector<double> magnitude;
  for (int iy = 0; iy < g.ny; ++iy) {
    for (int ix = 0; ix < g.nx; ++ix) {
      const std::size_t b = static_cast<std::size_t>(ix) + static_cast<std::size_t>(g.nx) * static_cast<std::size_t>(iy);
      csv += fmt::format("{:.6f},{:.6f},{:.9g},{}\n", 1e3 * g.centre_x(ix), 1e3 * g.centre_y(iy), field.mean[b],
                         field.count[b]);
      if (field.count[b] > 0) magnitude.push_back(std::abs(field.mean[b]));
    }
    csv += "\n";
  }
  folder.write_text(stem + ".csv", csv);
  const std::string outline_stem = stem + "_outlines";
  write_section_outlines(folder, outline_stem, outlines);

  // A scale symmetric about zero keeps forward and backward flow apart at a glance (white is zero). It ends at
  // the 99th percentile of |value|, so that a few fast particles next to a wall do not wash out the rest; the
  // bins beyond it take the end colours.
  double range = 0.0;
  if (!magnitude.empty()) {
    const auto at = magnitude.begin() + static_cast<std::ptrdiff_t>(0.99 * static_cast<double>(magnitude.size() - 1));
    std::nth_element(magnitude.begin(), at, magnitude.end());
    range = *at;
  }
  if (!(range > 0.0)) range = 1.0;
  const std::string script = fmt::format(
      "set datafile separator ','\nset size ratio -1\nset key off\nset title '{0}'\n"
      "set xrange [{1:.6f}:{2:.6f}]\nset yrange [{3:.6f}:{4:.6f}]\n"
      "set xlabel 'x (mm)'\nset ylabel 'y (mm)'\nset cblabel '{5} (colours end at the 99th percentile)'\n"
      "set palette defined (-1 '#2166ac', -0.5 '#92c5de', 0 'white', 0.5 '#f4a582', 1 '#b2182b')\n"
      "set cbrange [{6:.6g}:{7:.6g}]\n"
      "plot '{8}.csv' index 0 w filledcurves closed fc rgb '#d9d9d9' notitle, "
      "'{9}.csv' skip 1 u 1:2:3 w image notitle{10}\n",
      title, 1e3 * g.x_min, 1e3 * (g.x_min + g.nx * g.bin), 1e3 * g.y_min, 1e3 * (g.y_min + g.ny * g.bin), label,
      -range, range, outline_stem, stem, section_outline_plot(outline_stem, outlines));
  render_plot(folder, stem, script, 1100, 700);
}

void write_axial_velocity_section(RunFolder& folder, const std::string& stem, const sph::Particles& p,
                                  const geometry::ElementWalls& walls, const geometry::Box& box, double t, double z0,
                                  double dx, double cell_length) {
  const auto members = slab_members(p.z, {z0, dx, cell_length});
  const auto grid = grid_covering(box.lo.x(), box.lo.y(), box.hi.x(), box.hi.y(), dx);
  const auto field = bin_section(p.x, p.y, p.vz, members, grid);
  write_section_plot(folder, stem, field, element_section_outlines(walls, z0, t), "vz_m_s", "v_z (m/s)",
                     fmt::format("axial velocity at z = {:.3g} mm, t = {:.4g} s: {} particles within {:.3g} mm, "
                                 "bins of {:.3g} mm",
                                 1e3 * z0, t, members.size(), 1e3 * dx, 1e3 * dx));
}

}  // namespace tsesim::diag
