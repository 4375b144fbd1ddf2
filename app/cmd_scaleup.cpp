// tsesim scaleup: a process on one machine (NANO16: screw configuration, feed, speed) moved to another
// (MICRO27) by named rules (onedmodel/scaleup_rules.hpp), each proposal simulated with the 1-D model and
// reported side by side with the process.
#include <cstdio>
#include <optional>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "app/command.hpp"
#include "app/option_checks.hpp"
#include "common/config.hpp"
#include "common/output.hpp"
#include "onedmodel/element_library.hpp"
#include "onedmodel/library_errors.hpp"
#include "onedmodel/library_numerics.hpp"
#include "onedmodel/machine_limits.hpp"
#include "onedmodel/scaleup_error_spread.hpp"
#include "onedmodel/scaleup_inputs.hpp"
#include "onedmodel/scaleup_process.hpp"
#include "onedmodel/scaleup_report.hpp"
#include "onedmodel/scaleup_rules.hpp"
#include "onedmodel/scaleup_screw.hpp"
#include "onedmodel/scaleup_tradeoff.hpp"
#include "onedmodel/screw_config.hpp"

namespace tsesim::app {
namespace {

class ScaleupCommand : public Command {
 public:
  void configure(CLI::App& sub) override {
    sub.add_option("screw", screw_, "Screw configuration of the process (path, or name in configs/screws)")->required();
    sub.add_option(
        "--library-from", from_,
        "Element library of the process's machine (default: the configuration's, else configs/library/<machine>.json)");
    sub.add_option("--library-to", to_,
                   "Element library of the target machine (default: configs/library/<machine>.json of --screw-to, else "
                   "micro27.json)");
    sub.add_option("--screw-to", screw_to_,
                   "Screw configuration on the target machine (default: derived, geometrically similar: zones, T/D "
                   "and L/D kept)");
    sub.add_option("--feed-kg-h", feed_kg_h_, "Process feed rate in kg/h, overrides operating_point.feed_kg_h")
        ->check(check::Positive);
    sub.add_option("--speed-rpm", speed_rpm_, "Process screw speed in 1/min, overrides operating_point.speed_rpm")
        ->check(check::Positive);
    sub.add_option("--throughput-exponent", exponent_,
                   fmt::format("x of the rule throughput_power_law, Q2 = Q1 (D2/D1)^x at equal V* (default {:g})",
                               oned::kDefaultThroughputExponent))
        ->check(check::InRange(1.0, 4.0));
    sub.add_option("--cell-mm", cell_mm_,
                   "Cell length in mm of the process and of the target screw, overrides the process's "
                   "numerics.cell_length_mm (a derived screw takes the process's cells)")
        ->check(check::Positive);
    sub.add_flag("--error-spread", error_spread_,
                 "Also re-solve equal_sme with each coefficient of each library at -/+ its error (stated in the "
                 "library: statistical and numerical) and report the speed's range (error_spread.csv; about 4 1-D "
                 "model runs per coefficient)");
    sub.add_option("-o,--output", output_, "Run folder (default: out/scaleup-<screw name>)")
        ->check(check::OutputFolder);
    sub.footer(
        "Rules at equal V* = Q/(n D^3): equal_vstar n2 = n1; throughput_power_law Q2 = Q1 (D2/D1)^x; "
        "equal_tip_speed n2 = n1 D1/D2; equal_max_shear_rate n2 = n1 (D1/D2)(gap2/gap1); equal_sme, "
        "equal_residence_time and equal_melt_temperature solve n2 with the 1-D model. equal_kneading_fill solves the "
        "feed at n2 = n1. equal_sme_and_kneading_fill and equal_melt_temperature_at_power_law (Q2 = Q1 (D2/D1)^x) "
        "solve speed and feed together, within the target machine's speed range. A derived target screw keeps L/D, "
        "the zones and each element's T/D (nearest catalog element of its class), scales the die by D2/D1 and keeps "
        "the process's cells. Warnings name what differs "
        "between the two libraries' numerics and every substitution without a close element.");
  }

  int run(const Context& ctx) override {
    using namespace tsesim::oned;
    ScrewConfig cfg = scaleup_process_config(load_screw_config(config::resolve(screw_, "screws")));
    if (feed_kg_h_) cfg.op.feed_kg_s = *feed_kg_h_ / 3600.0;
    if (speed_rpm_) cfg.op.speed_rev_s = *speed_rpm_ / 60.0;
    if (cell_mm_) cfg.numerics.cell_length_m = *cell_mm_ * 1e-3;
    const auto from_path = !from_.empty() || !cfg.library.empty()
                               ? library_path(cfg, from_)
                               : library_or_shipped("", cfg.machine, "--library-from");
    std::optional<std::filesystem::path> screw_to;
    if (!screw_to_.empty()) screw_to = config::resolve(screw_to_, "screws");
    const std::string to_machine = screw_to ? load_screw_config(*screw_to).machine : "micro27";
    const auto to_path = library_or_shipped(to_, to_machine, "--library-to");
    const ElementLibrary from = load_library(from_path), to = load_library(to_path);

    std::vector<std::string> warnings = numerics_warnings(from, to);
    const std::vector<ErrorBound> bounds = error_bounds(from, to);
    ProcessRun process(cfg, from);
    TargetScrew target = screw_to ? given_target_screw(*screw_to, cfg, to) : derive_target_screw(cfg, from, to);
    if (cell_mm_ && screw_to) {
      target.config.numerics.cell_length_m = *cell_mm_ * 1e-3;
      target.document["numerics"]["cell_length_mm"] = *cell_mm_;
    }
    for (auto& w : substitution_warnings(target, from.machine.name, to.machine.name)) warnings.push_back(std::move(w));
    ScaleInput in{from.machine.bore_m, to.machine.bore_m, cfg.op, process.metrics()};
    in.throughput_exponent = exponent_;
    in.gap_from_m = 0.5 * (from.machine.bore_m - from.machine.screw_diameter_m);
    in.gap_to_m = 0.5 * (to.machine.bore_m - to.machine.screw_diameter_m);
    const MachineLimits limits = load_machine_limits(target.config.machine);
    if (limits.speed_min_rpm) in.speed_min_rev_s = *limits.speed_min_rpm / 60.0;
    if (limits.speed_max_rpm) in.speed_max_rev_s = *limits.speed_max_rpm / 60.0;

    TargetRuns runs(target, to);
    std::vector<Proposal> proposals;
    for (const ScaleRule rule : all_scale_rules()) {
      try {
        proposals.push_back(propose(rule, in, runs.metrics()));
      } catch (const std::runtime_error& e) {
        warnings.push_back(fmt::format("rule {} left out: {}", rule_name(rule), e.what()));
        continue;
      }
      spdlog::info("{}: {:.4g} rpm, {:.4g} kg/h", rule_name(rule), proposals.back().op.speed_rev_s * 60.0,
                   proposals.back().op.feed_kg_s * 3600.0);
    }
    std::vector<ScaleupColumn> columns{{"process", &process, nullptr}};
    for (const auto& p : proposals) columns.push_back({rule_name(p.rule), &runs.at(p.op), &p});
    std::vector<FamilyPoint> family;
    for (const double x : family_exponents()) {
      ScaleInput at_x = in;
      at_x.throughput_exponent = x;
      family.push_back({x, &runs.at(propose(ScaleRule::throughput_power_law, at_x, runs.metrics()).op)});
    }
    ScaleupStatements statements{warnings, oned::statements(bounds), std::nullopt};
    if (error_spread_)
      statements.spread = spread_of_equal_sme(proposals, {cfg, from, to, target, in}, statements.warnings);
    for (const auto& w : statements.warnings) spdlog::warn("{}", w);
    log_error_bounds(bounds);
    if (statements.spread) spdlog::info("{}", spread_statement(*statements.spread));

    RunFolder folder(output_.empty() ? default_output_dir("scaleup", cfg.name) : std::filesystem::path(output_),
                     "scaleup", ctx.command_line);
    write_scaleup(folder, columns, target, statements, ctx.command_line);
    write_tradeoff(folder, columns, family);
    folder.finish({{"screw_config", cfg.file.string()},
                   {"library_from", from_path.string()},
                   {"library_to", to_path.string()},
                   {"screw_to", screw_to ? nlohmann::json(screw_to->string()) : nlohmann::json("derived")},
                   {"feed_kg_h", cfg.op.feed_kg_s * 3600.0},
                   {"speed_rpm", cfg.op.speed_rev_s * 60.0},
                   {"throughput_exponent", exponent_},
                   {"error_spread", error_spread_},
                   {"cell_length_mm", cfg.numerics.cell_length_m * 1e3}},
                  scaleup_json(columns, target, statements));
    if (!ctx.quiet) std::fputs(side_by_side(columns).terminal().c_str(), stdout);
    spdlog::info("wrote {}", folder.dir().string());
    return 0;
  }

 private:
  // equal_sme's speed re-solved with the coefficients at -/+ their errors; nothing (and a warning) where the rule
  // was left out or a moved library has no answer.
  static std::optional<oned::SpeedSpread> spread_of_equal_sme(const std::vector<oned::Proposal>& proposals,
                                                             const oned::SpreadInputs& inputs,
                                                             std::vector<std::string>& warnings) {
    for (const auto& p : proposals) {
      if (p.rule != oned::ScaleRule::equal_sme) continue;
      try {
        return oned::equal_sme_speed_spread(inputs, p.op.speed_rev_s);
      } catch (const std::runtime_error& e) {
        warnings.push_back(fmt::format("error spread of equal_sme left out: {}", e.what()));
        return std::nullopt;
      }
    }
    warnings.push_back("error spread of equal_sme left out: the rule has no answer");
    return std::nullopt;
  }

  std::string screw_, from_, to_, screw_to_, output_;
  bool error_spread_ = false;
  std::optional<double> feed_kg_h_, speed_rpm_, cell_mm_;
  double exponent_ = oned::kDefaultThroughputExponent;
};

}  // namespace
TSESIM_REGISTER_COMMAND(ScaleupCommand, "scaleup", 12,
                        "Scale a process to another machine by named rules, 1-D model of each");
}  // namespace tsesim::app
