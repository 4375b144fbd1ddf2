#include "common/plot.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "common/parallel.hpp"

namespace tsesim {

bool gnuplot_available() {
  static const bool ok = std::system("gnuplot -e \"set terminal pngcairo\" >/dev/null 2>&1") == 0;
  return ok;
}

PlotResult render_plot(RunFolder& folder, const std::string& stem, const std::string& script, int width_px,
                       int height_px) {
  PlotResult res;
  const std::string png = stem + ".png";
  const std::string tmp_png = fmt::format(".{}.tmp{}.png", stem, ::getpid());
  const std::string full = fmt::format(
      "set terminal pngcairo size {},{} font 'Sans,11' noenhanced\nset output '{}'\n{}\nset output\n", width_px,
      height_px, tmp_png, script);
  folder.write_text(stem + ".gp", full);
  if (!is_output_rank()) return res;
  if (!gnuplot_available()) {
    res.message = fmt::format("gnuplot not found: {}.gp written, {} not rendered (apt-get install gnuplot-nox)", stem, png);
    spdlog::warn(res.message);
    return res;
  }
  const std::string cmd = fmt::format("cd '{}' && gnuplot '{}.gp' >'.{}.log' 2>&1", folder.dir().string(), stem, stem);
  namespace fs = std::filesystem;
  std::error_code ec;
  if (std::system(cmd.c_str()) != 0 || !fs::exists(folder.path(tmp_png))) {
    res.message = fmt::format("gnuplot failed on {}.gp (see .{}.log)", stem, stem);
    spdlog::warn(res.message);
    fs::remove(folder.path(tmp_png), ec);
    return res;
  }
  fs::rename(folder.path(tmp_png), folder.path(png), ec);
  fs::remove(folder.path("." + stem + ".log"), ec);
  folder.record(png);
  res.rendered = !ec;
  return res;
}

}  // namespace tsesim
