// tsesim geometry: derived quantities of a screw element, a cross-section picture, a surface for ParaView and STL of
// the barrel and each screw.
#include <cmath>
#include <iostream>
#include <numbers>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "app/command.hpp"
#include "app/option_checks.hpp"
#include "common/output.hpp"
#include "common/plot.hpp"
#include "sph/geometry/element_geometry.hpp"
#include "sph/geometry/gap_survey.hpp"
#include "sph/geometry/surface_mesh.hpp"

namespace tsesim::app {
namespace {

using geometry::Vec2;

std::string outline_csv(const std::vector<Vec2>& ring) {
  std::string out = "x_mm,y_mm\n";
  for (std::size_t i = 0; i <= ring.size(); ++i) {
    const Vec2& p = ring[i % ring.size()];  // closed: the first point again at the end
    out += fmt::format("{:.6f},{:.6f}\n", 1e3 * p.x(), 1e3 * p.y());
  }
  return out;
}

class GeometryCommand : public Command {
 public:
  void configure(CLI::App& sub) override {
    sub.add_option("element", element_, "Element (name like nano16/C15 in configs/elements, or a path)")->required();
    sub.add_flag("--json", json_,
                 "Print the derived quantities as one JSON object (A_free_mm2, V_free_mm3, length_mm, period_mm, "
                 "tip_angle_deg, channel_depth_mm, clearances and the smallest 3-D screw gap in mm)");
    sub.add_option("--angle-deg", angle_deg_,
                   "Screw rotation angle of the pictures, the surface and the STL files, in the running sense [deg]")
        ->check(check::Finite);
    sub.add_option("--z-mm", z_mm_, "Axial position of the cross-section picture [mm]")->check(check::Finite);
    sub.add_option("-o,--output", output_, "Run folder (default out/geometry-<element>)")->check(check::OutputFolder);
  }

  int run(const Context& ctx) override {
    const auto g = geometry::ElementGeometry::load(element_);
    const nlohmann::json q = derived_quantities(g);
    if (!(std::abs(z_mm_) < 1e6)) throw InputError(fmt::format("--z-mm {}: expected a finite position", z_mm_));

    const std::string stem = std::filesystem::path(element_).stem().string();
    RunFolder folder(output_.empty() ? default_output_dir("geometry", g.machine().name + "-" + stem)
                                     : std::filesystem::path(output_),
                     "geometry", ctx.command_line);
    // The screws run clockwise seen from +z (screw_wall.hpp), so the running sense is a negative turn.
    const double turn = -angle_deg_ / kDeg;
    const auto plot = write_section(folder, g, turn);
    write_surfaces(folder, g, turn);
    folder.write_json("geometry.json", q);
    folder.finish({{"element", element_}, {"angle_deg", angle_deg_}, {"z_mm", z_mm_}}, q);

    if (json_) {
      std::cout << q.dump() << "\n";
      return 0;
    }
    print_quantities(g, q);
    if (!plot.rendered) spdlog::warn("section.png not rendered: {}", plot.message);
    spdlog::info("wrote {}", folder.dir().string());
    return 0;
  }

 private:
  static constexpr double kDeg = 180.0 / std::numbers::pi;

  static nlohmann::json derived_quantities(const geometry::ElementGeometry& g) {
    const auto d = g.derived();
    return {{"A_free_mm2", d.free_area * 1e6},
            {"V_free_mm3", d.free_volume * 1e9},
            {"length_mm", d.length * 1e3},
            {"period_mm", d.period * 1e3},
            {"tip_angle_deg", d.tip_angle * kDeg},
            {"channel_depth_mm", d.channel_depth * 1e3},
            {"screw_barrel_clearance_mm", g.screw_barrel_clearance() * 1e3},
            {"screw_screw_clearance_mm", g.screw_screw_clearance() * 1e3},
            {"smallest_screw_gap_3d_mm", geometry::smallest_screw_gap(g) * 1e3}};
  }

  // The cross-section at --z-mm: the outlines' CSV files and section.png.
  PlotResult write_section(RunFolder& folder, const geometry::ElementGeometry& g, double turn) const {
    const double z = 1e-3 * z_mm_;
    const auto walls = g.walls(0.0, 0.0);
    folder.write_text("barrel.csv", outline_csv(g.bore().outline(720)));
    folder.write_text("screw1.csv", outline_csv(geometry::section_outline(*walls.screw1, z, turn, 90)));
    folder.write_text("screw2.csv", outline_csv(geometry::section_outline(*walls.screw2, z, turn, 90)));
    return render_plot(
        folder, "section",
        fmt::format("set datafile separator ','\nset size ratio -1\nset key off\n"
                    "set title '{} {} at z = {:g} mm, screws turned by {:g} deg'\n"
                    "set xlabel 'x [mm]'\nset ylabel 'y [mm]'\n"
                    "plot 'barrel.csv' skip 1 with filledcurves closed fc rgb '#cfe3f7', "
                    "'screw1.csv' skip 1 with filledcurves closed fc rgb '#7f7f7f', "
                    "'screw2.csv' skip 1 with filledcurves closed fc rgb '#7f7f7f', "
                    "'barrel.csv' skip 1 with lines lc rgb 'black' lw 1.5, "
                    "'screw1.csv' skip 1 with lines lc rgb 'black' lw 1.5, "
                    "'screw2.csv' skip 1 with lines lc rgb 'black' lw 1.5\n",
                    g.machine().name, g.element().name, z_mm_, angle_deg_));
  }

  // The element's surface for ParaView (surface.vtk) and each part's STL.
  void write_surfaces(RunFolder& folder, const geometry::ElementGeometry& g, double turn) const {
    const auto surface = geometry::element_surface(g, turn);
    folder.write_text("surface.vtk", geometry::to_vtk(surface, fmt::format("tsesim {} {} surface [m]; part 0 barrel, "
                                                                           "1 screw 1, 2 screw 2",
                                                                           g.machine().name, g.element().name)));
    const char* part_names[] = {"barrel", "screw1", "screw2"};
    for (int part = 0; part < 3; ++part)
      folder.write_text(fmt::format("{}.stl", part_names[part]),
                        geometry::to_stl(geometry::surface_parts(surface, {part}),
                                         fmt::format("tsesim {} {} {} [m], screws at {:g} deg", g.machine().name,
                                                     g.element().name, part_names[part], angle_deg_)));
  }

  // The derived quantities as a table.
  void print_quantities(const geometry::ElementGeometry& g, const nlohmann::json& q) const {
    const auto at = [&q](const char* key) { return q[key].get<double>(); };
    std::printf("%s %s (%s)\n", g.machine().name.c_str(), g.element().name.c_str(), element_.c_str());
    std::printf("  A_free            %12.4f mm2\n", at("A_free_mm2"));
    std::printf("  V_free            %12.3f mm3\n", at("V_free_mm3"));
    std::printf("  length            %12.4f mm\n", at("length_mm"));
    std::printf("  axial period      %12.4f mm\n", at("period_mm"));
    std::printf("  tip angle         %12.4f deg\n", at("tip_angle_deg"));
    std::printf("  channel depth     %12.4f mm\n", at("channel_depth_mm"));
    std::printf("  screw-barrel gap  %12.4f mm\n", at("screw_barrel_clearance_mm"));
    std::printf("  screw-screw gap   %12.4f mm (in the cross-section)\n", at("screw_screw_clearance_mm"));
    std::printf("  smallest 3-D gap  %12.4f mm (between the screws, sampled)\n", at("smallest_screw_gap_3d_mm"));
    std::fflush(stdout);
  }

  std::string element_, output_;
  bool json_ = false;
  double angle_deg_ = 0.0, z_mm_ = 0.0;
};

}  // namespace
TSESIM_REGISTER_COMMAND(GeometryCommand, "geometry", 20,
                        "Derived quantities, cross-section PNG, surface (.vtk) and STL of a screw element");
}  // namespace tsesim::app
