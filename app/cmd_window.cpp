// tsesim window: the operating window of a screw, the closed-form steady state on a grid of feed rates and
// speeds (die pressure, peak pressure, melt temperature at the die, SME, mean residence time, kneading-zone
// fill), with the machine's limits marked; window.csv and one heat map per quantity.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "app/command.hpp"
#include "app/option_checks.hpp"
#include "common/config.hpp"
#include "common/errors.hpp"
#include "common/output.hpp"
#include "common/plot.hpp"
#include "onedmodel/element_library.hpp"
#include "onedmodel/machine_limits.hpp"
#include "onedmodel/operating_window.hpp"
#include "onedmodel/screw.hpp"
#include "onedmodel/screw_config.hpp"

namespace tsesim::app {
namespace {

struct Interval {
  double lo, hi;
};

// "A:B" with finite 0 < A < B.
Interval parse_interval(const std::string& option, const std::string& text) {
  const auto colon = text.find(':');
  const auto fail = [&] {
    return InputError(fmt::format("{}: expected A:B with finite numbers 0 < A < B, found \"{}\"", option, text));
  };
  if (colon == std::string::npos) throw fail();
  try {
    std::size_t used_a = 0, used_b = 0;
    const std::string a = text.substr(0, colon), b = text.substr(colon + 1);
    const Interval i{std::stod(a, &used_a), std::stod(b, &used_b)};
    if (used_a != a.size() || used_b != b.size() || !std::isfinite(i.lo) || !std::isfinite(i.hi) || !(i.lo > 0.0) ||
        !(i.hi > i.lo))
      throw fail();
    return i;
  } catch (const std::logic_error&) {
    throw fail();
  }
}

struct Quantity {
  int column;
  const char* stem;
  const char* title;
};
constexpr Quantity kQuantities[] = {{4, "die_pressure", "die pressure (bar)"},
                                    {5, "peak_pressure", "peak pressure (bar)"},
                                    {6, "melt_temperature", "melt temperature at the die (°C)"},
                                    {7, "sme", "specific mechanical energy (kJ/kg)"},
                                    {8, "residence_time", "mean residence time (s)"},
                                    {9, "kneading_fill", "fill of the kneading elements"}};

class WindowCommand : public Command {
 public:
  void configure(CLI::App& sub) override {
    sub.add_option("screw", screw_, "Screw configuration (path, or name in configs/screws)")->required();
    sub.add_option("--library", library_,
                   "Element library JSON (default: the configuration's, else configs/library/<machine>.json)");
    sub.add_option("--feed-kg-h", feed_, "Feed rates A:B in kg/h")->required();
    sub.add_option("--speed-rpm", speed_, "Screw speeds C:D in 1/min")->required();
    sub.add_option("--points", points_, "Values per axis (default 20)")->check(CLI::Range(1, 1000));
    sub.add_option("-o,--output", output_, "Output folder (default: out/window-<screw name>)")
        ->check(check::OutputFolder);
  }

  int run(const Context& ctx) override {
    using namespace tsesim::oned;
    const Interval feed = parse_interval("--feed-kg-h", feed_), speed = parse_interval("--speed-rpm", speed_);
    const ScrewConfig cfg = load_screw_config(config::resolve(screw_, "screws"));
    const auto lib_path = library_path(cfg, library_);
    const ElementLibrary lib = load_library(lib_path);
    const Screw screw = build_screw(cfg, lib);
    const MachineLimits limits = load_machine_limits(cfg.machine);

    const auto step = [this](const Interval& i) { return points_ > 1 ? (i.hi - i.lo) / (points_ - 1) : i.lo; };
    const auto t0 = std::chrono::steady_clock::now();
    const auto points =
        operating_window(screw, cfg, grid(feed.lo, feed.hi, points_), grid(speed.lo, speed.hi, points_), limits);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    RunFolder folder(output_.empty() ? default_output_dir("window", cfg.name) : std::filesystem::path(output_),
                     "window", ctx.command_line);
    folder.write_text("window.csv", window_csv(points));
    for (const auto& q : kQuantities) {
      if (q.column == 6 && !cfg.barrel) continue;
      render_plot(folder, std::string("window_") + q.stem,
                  window_plot_script(q.column, q.title, step(speed), step(feed)), 900, 700);
    }
    std::size_t feasible = 0, within = 0;
    for (const auto& w : points) {
      feasible += w.feasible();
      within += w.feasible() && w.beyond_limits.empty();
    }
    folder.finish({{"screw_config", cfg.file.string()},
                   {"library", lib_path.string()},
                   {"feed_kg_h", {feed.lo, feed.hi}},
                   {"speed_rpm", {speed.lo, speed.hi}},
                   {"points_per_axis", points_}},
                  {{"points", points.size()},
                   {"feasible", feasible},
                   {"within_machine_limits", within},
                   {"closed_form_seconds", seconds}});
    if (!ctx.quiet)
      std::printf("%s", fmt::format("{} x {} operating points of {} in {:.3g} s: {} possible, {} within the machine's "
                                    "limits\n",
                                    points_, points_, cfg.name, seconds, feasible, within)
                            .c_str());
    spdlog::info("wrote {}", folder.dir().string());
    return 0;
  }

 private:
  std::string screw_, library_, output_, feed_, speed_;
  int points_ = 20;
};

}  // namespace
TSESIM_REGISTER_COMMAND(WindowCommand, "window", 11, "Operating window of a screw: feed x speed maps");
}  // namespace tsesim::app
