// tsesim run: the 1-D process model of a whole screw configuration, from an empty screw to steady state
// (and through a step in feed or speed), with profiles, power, residence time distribution and mixedness.
#include <cmath>
#include <cstdio>

#include <spdlog/spdlog.h>

#include "app/command.hpp"
#include "app/option_checks.hpp"
#include "common/config.hpp"
#include "common/errors.hpp"
#include "common/folder_lock.hpp"
#include "common/output.hpp"
#include "onedmodel/cell_layout.hpp"
#include "onedmodel/element_library.hpp"
#include "onedmodel/energy_balance.hpp"
#include "onedmodel/machine_limits.hpp"
#include "onedmodel/process_simulation.hpp"
#include "onedmodel/profiles.hpp"
#include "onedmodel/report.hpp"
#include "onedmodel/rtd.hpp"
#include "onedmodel/screw.hpp"
#include "onedmodel/screw_config.hpp"
#include "onedmodel/steady_analysis.hpp"

namespace tsesim::app {
namespace {

class RunCommand : public Command {
 public:
  void configure(CLI::App& sub) override {
    sub.add_option("screw", screw_, "Screw configuration (path, or name in configs/screws)")->required();
    sub.add_option("--library", library_,
                   "Element library JSON (default: the configuration's, else configs/library/<machine>.json)");
    sub.add_option("-o,--output", output_, "Run folder (default: out/run-<screw name>)")
        ->check(check::OutputFolder);
    sub.add_option("--feed-kg-h", feed_kg_h_, "Feed rate in kg/h, overrides operating_point.feed_kg_h")
        ->check(check::number(oned::kFeedRangeKgH));
    sub.add_option("--speed-rpm", speed_rpm_, "Screw speed in 1/min, overrides operating_point.speed_rpm")
        ->check(check::number(oned::kSpeedRangeRpm));
    sub.add_option("--step-feed-kg-h", step_feed_kg_h_, "Feed rate in kg/h after a step (transient run)")
        ->check(check::number(oned::kFeedRangeKgH));
    sub.add_option("--step-speed-rpm", step_speed_rpm_, "Screw speed in 1/min after a step (transient run)")
        ->check(check::number(oned::kSpeedRangeRpm));
    sub.add_option("--cell-mm", cell_mm_,
                   fmt::format("Cell length in mm, overrides numerics.cell_length_mm (elements where a filled zone "
                               "starts get cells {:g} times shorter, but no shorter than {:g} mm)",
                               oned::kFrontRefinement, oned::kMinFrontCell_m * 1e3))
        ->check(check::Positive);
    sub.add_option("--step-at-s", step_at_s_,
                   "Time of the step in s after start-up from an empty screw (default: once steady)")
        ->check(check::Positive);
  }

  int run(const Context& ctx) override {
    using namespace tsesim::oned;
    ScrewConfig cfg = load_screw_config(config::resolve(screw_, "screws"));
    const std::filesystem::path out =
        output_.empty() ? default_output_dir("run", cfg.name) : std::filesystem::path(output_);
    hold_folder_lock(out, "output folder");  // a second run into it is refused before any work
    if (feed_kg_h_) cfg.op.feed_kg_s = *feed_kg_h_ / 3600.0;
    if (speed_rpm_) cfg.op.speed_rev_s = *speed_rpm_ / 60.0;
    if (cell_mm_) cfg.numerics.cell_length_m = *cell_mm_ * 1e-3;
    const auto lib_path = library_path(cfg, library_);
    const ElementLibrary lib = load_library(lib_path);

    std::vector<Phase> phases{{cfg.op}};
    const bool step = step_feed_kg_h_ || step_speed_rpm_;
    if (step_at_s_ && !step) throw InputError("--step-at-s needs --step-feed-kg-h or --step-speed-rpm");
    if (step) {
      OperatingPoint after = cfg.op;
      if (step_feed_kg_h_) after.feed_kg_s = *step_feed_kg_h_ / 3600.0;
      if (step_speed_rpm_) after.speed_rev_s = *step_speed_rpm_ / 60.0;
      phases.push_back({after, step_at_s_ ? *step_at_s_ : std::nan("")});
    }
    std::vector<OperatingPoint> points;
    for (const auto& ph : phases) points.push_back(ph.op);
    const Barrel* barrel = cfg.barrel ? &*cfg.barrel : nullptr;
    const Screw screw = cut_for_zone_fronts(build_screw(cfg, lib), cfg.material, cfg.die, cfg.numerics, points, barrel);

    ProcessSimulation sim(screw, cfg.material, cfg.die, cfg.numerics, cfg.barrel);
    const SimulationResult result = sim.run(phases);
    const FlowModel& model = sim.model();
    const SteadyProfiles profiles = evaluate_profiles(model, result.fill);
    const SteadyAnalysis analysis = analyse_steady(model);
    const Rtd rtd = residence_time_distribution(model, result.fill);
    std::optional<MeltTemperatures> temperatures;
    if (barrel) temperatures = melt_temperatures(model, profiles, analysis, *barrel);
    const auto limits = check_limits(load_machine_limits(cfg.machine), profiles.power_W,
                                     model.operating_point().speed_rev_s, profiles.peak_pressure_Pa);
    for (const auto& c : limits)
      if (c.exceeded()) spdlog::warn("beyond the machine's limits: {}", c.message());

    RunFolder folder(out, "run", ctx.command_line);
    const RunOutcome outcome{cfg, lib_path, model, result, profiles, analysis, rtd, temperatures, limits};
    write_report(folder, outcome);
    nlohmann::json inputs{{"screw_config", cfg.file.string()},
                          {"library", lib_path.string()},
                          {"feed_kg_h", cfg.op.feed_kg_s * 3600.0},
                          {"speed_rpm", cfg.op.speed_rev_s * 60.0},
                          {"cell_length_mm", cfg.numerics.cell_length_m * 1e3},
                          {"compressibility_per_Pa", cfg.numerics.compressibility_per_Pa},
                          {"steady_tolerance", cfg.numerics.steady_tolerance}};
    if (step)
      inputs["step"] = {{"feed_kg_h", phases[1].op.feed_kg_s * 3600.0},
                        {"speed_rpm", phases[1].op.speed_rev_s * 60.0},
                        {"at_s", step_at_s_ ? nlohmann::json(*step_at_s_) : nlohmann::json("once steady")}};
    folder.finish(inputs, summary_json(outcome));
    if (!ctx.quiet) std::fputs(summary_table(outcome).c_str(), stdout);
    spdlog::info("wrote {}", folder.dir().string());
    return 0;
  }

 private:
  std::string screw_, library_, output_;
  std::optional<double> feed_kg_h_, speed_rpm_, cell_mm_, step_feed_kg_h_, step_speed_rpm_, step_at_s_;
};

}  // namespace
TSESIM_REGISTER_COMMAND(RunCommand, "run", 10, "1-D process model of a screw configuration");
}  // namespace tsesim::app
