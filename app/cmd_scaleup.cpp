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
    const ScrewConfig cfg = process_config();
    const ScaleupFiles files = resolve_files(cfg);
    const ElementLibrary from = load_library(files.from_library), to = load_library(files.to_library);

    std::vector<std::string> warnings = numerics_warnings(from, to);
    const std::vector<ErrorBound> bounds = error_bounds(from, to);
    ProcessRun process(cfg, from);
    const TargetScrew target = target_screw(files, cfg, from, to);
    for (auto& w : substitution_warnings(target, from.machine.name, to.machine.name)) warnings.push_back(std::move(w));
    const ScaleInput in = scale_input(cfg, process, from, to, target);

    TargetRuns runs(target, to);
    const std::vector<Proposal> proposals = propose_by_every_rule(in, runs, warnings);
    std::vector<ScaleupColumn> columns{{"process", &process, nullptr}};
    for (const auto& p : proposals) columns.push_back({rule_name(p.rule), &runs.at(p.op), &p});
    const std::vector<FamilyPoint> family = power_law_family(in, runs);
    ScaleupStatements statements{warnings, oned::statements(bounds), std::nullopt};
    if (error_spread_)
      statements.spread = spread_of_equal_sme(proposals, {cfg, from, to, target, in}, statements.warnings);
    log_statements(statements, bounds);
    write_run_folder(ctx, files, cfg, columns, family, target, statements);
    return 0;
  }

 private:
  // The files the scale-up reads besides the process's screw configuration.
  struct ScaleupFiles {
    std::filesystem::path from_library, to_library;
    std::optional<std::filesystem::path> screw_to;  // none: the target screw is derived
  };

  // The process's screw configuration with the operating point and cells of the options.
  oned::ScrewConfig process_config() const {
    oned::ScrewConfig cfg = oned::scaleup_process_config(oned::load_screw_config(config::resolve(screw_, "screws")));
    if (feed_kg_h_) cfg.op.feed_kg_s = *feed_kg_h_ / 3600.0;
    if (speed_rpm_) cfg.op.speed_rev_s = *speed_rpm_ / 60.0;
    if (cell_mm_) cfg.numerics.cell_length_m = *cell_mm_ * 1e-3;
    return cfg;
  }

  ScaleupFiles resolve_files(const oned::ScrewConfig& cfg) const {
    ScaleupFiles files;
    files.from_library = !from_.empty() || !cfg.library.empty()
                             ? oned::library_path(cfg, from_)
                             : oned::library_or_shipped("", cfg.machine, "--library-from");
    if (!screw_to_.empty()) files.screw_to = config::resolve(screw_to_, "screws");
    const std::string to_machine = files.screw_to ? oned::load_screw_config(*files.screw_to).machine : "micro27";
    files.to_library = oned::library_or_shipped(to_, to_machine, "--library-to");
    return files;
  }

  // The given target screw, with the cells of --cell-mm, or the one derived from the process's.
  oned::TargetScrew target_screw(const ScaleupFiles& files, const oned::ScrewConfig& cfg,
                                 const oned::ElementLibrary& from, const oned::ElementLibrary& to) const {
    if (!files.screw_to) return oned::derive_target_screw(cfg, from, to);
    oned::TargetScrew target = oned::given_target_screw(*files.screw_to, cfg, to);
    if (cell_mm_) {
      target.config.numerics.cell_length_m = *cell_mm_ * 1e-3;
      target.document["numerics"]["cell_length_mm"] = *cell_mm_;
    }
    return target;
  }

  // What the rules solve from: the two machines' bores and gaps, the process and the target's speed range.
  oned::ScaleInput scale_input(const oned::ScrewConfig& cfg, const oned::ProcessRun& process,
                               const oned::ElementLibrary& from, const oned::ElementLibrary& to,
                               const oned::TargetScrew& target) const {
    oned::ScaleInput in{from.machine.bore_m, to.machine.bore_m, cfg.op, process.metrics()};
    in.throughput_exponent = exponent_;
    in.gap_from_m = 0.5 * (from.machine.bore_m - from.machine.screw_diameter_m);
    in.gap_to_m = 0.5 * (to.machine.bore_m - to.machine.screw_diameter_m);
    const oned::MachineLimits limits = oned::load_machine_limits(target.config.machine);
    if (limits.speed_min_rpm) in.speed_min_rev_s = *limits.speed_min_rpm / 60.0;
    if (limits.speed_max_rpm) in.speed_max_rev_s = *limits.speed_max_rpm / 60.0;
    return in;
  }

  // A rule without an answer is left out with a warning.
  static std::vector<oned::Proposal> propose_by_every_rule(const oned::ScaleInput& in, oned::TargetRuns& runs,
                                                           std::vector<std::string>& warnings) {
    std::vector<oned::Proposal> proposals;
    for (const oned::ScaleRule rule : oned::all_scale_rules()) {
      try {
        proposals.push_back(oned::propose(rule, in, runs.metrics()));
      } catch (const std::runtime_error& e) {
        warnings.push_back(fmt::format("rule {} left out: {}", oned::rule_name(rule), e.what()));
        continue;
      }
      spdlog::info("{}: {:.4g} rpm, {:.4g} kg/h", oned::rule_name(rule), proposals.back().op.speed_rev_s * 60.0,
                   proposals.back().op.feed_kg_s * 3600.0);
    }
    return proposals;
  }

  // throughput_power_law at each exponent of the plotted family.
  static std::vector<oned::FamilyPoint> power_law_family(const oned::ScaleInput& in, oned::TargetRuns& runs) {
    std::vector<oned::FamilyPoint> family;
    for (const double x : oned::family_exponents()) {
      oned::ScaleInput at_x = in;
      at_x.throughput_exponent = x;
      family.push_back({x, &runs.at(oned::propose(oned::ScaleRule::throughput_power_law, at_x, runs.metrics()).op)});
    }
    return family;
  }

  static void log_statements(const oned::ScaleupStatements& statements, const std::vector<oned::ErrorBound>& bounds) {
    for (const auto& w : statements.warnings) spdlog::warn("{}", w);
    oned::log_error_bounds(bounds);
    if (statements.spread) spdlog::info("{}", oned::spread_statement(*statements.spread));
  }

  void write_run_folder(const Context& ctx, const ScaleupFiles& files, const oned::ScrewConfig& cfg,
                        const std::vector<oned::ScaleupColumn>& columns, const std::vector<oned::FamilyPoint>& family,
                        const oned::TargetScrew& target, const oned::ScaleupStatements& statements) const {
    RunFolder folder(output_.empty() ? default_output_dir("scaleup", cfg.name) : std::filesystem::path(output_),
                     "scaleup", ctx.command_line);
    oned::write_scaleup(folder, columns, target, statements, ctx.command_line);
    oned::write_tradeoff(folder, columns, family);
    folder.finish({{"screw_config", cfg.file.string()},
                   {"library_from", files.from_library.string()},
                   {"library_to", files.to_library.string()},
                   {"screw_to", files.screw_to ? nlohmann::json(files.screw_to->string()) : nlohmann::json("derived")},
                   {"feed_kg_h", cfg.op.feed_kg_s * 3600.0},
                   {"speed_rpm", cfg.op.speed_rev_s * 60.0},
                   {"throughput_exponent", exponent_},
                   {"error_spread", error_spread_},
                   {"cell_length_mm", cfg.numerics.cell_length_m * 1e3}},
                  oned::scaleup_json(columns, target, statements));
    if (!ctx.quiet) std::fputs(oned::side_by_side(columns).terminal().c_str(), stdout);
    spdlog::info("wrote {}", folder.dir().string());
  }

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
