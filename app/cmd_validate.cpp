// tsesim validate: the SPH solver against the exact solutions of docs/architecture.md §6. Under MPI each case is split
// over the ranks, and only rank 0 prints.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "app/command.hpp"
#include "app/option_checks.hpp"
#include "app/parameter_options.hpp"
#include "common/output.hpp"
#include "common/parallel.hpp"
#include "sph/scene/validation.hpp"
#include "sph/scene/validation_report.hpp"

namespace tsesim::app {
namespace {

class ValidateCommand : public Command {
 public:
  void configure(CLI::App& sub) override {
    sub.add_option("case", case_, fmt::format("Case: {} (all when omitted)", fmt::join(sph::validation_cases(), ", ")))
        ->check(CLI::IsMember(sph::validation_cases()));
    sub.add_flag("--json", json_, "Print a JSON list of {case, measured, exact, rel_error} instead of a table");
    sub.add_option("--resolution", opt_.resolution, "Particles across the channel or gap [-]")
        ->check(check::InRange(8, 200));
    sub.add_option("--viscous-times", opt_.viscous_times, "Run length in viscous times W^2/nu [-]")
        ->check(check::Positive);
    options_.emplace(sub);
    options_->add("wall_beta_max", opt_.wall_beta_max);
    options_->add("repulsion_r0_over_dx", opt_.repulsion_r0_over_dx);
    options_->add("density_diffusion_delta", opt_.density_diffusion_delta);
    options_->add("sound_speed_m_s", opt_.sound_speed, " (1 m/s keeps Mach at 0.01 for the flows' 1 cm/s)");
    options_->add("shifting_speed_m_s", opt_.shifting_speed, " (the flows' largest speed is 1 cm/s)");
    options_->add("tensile_instability_control", opt_.tensile_instability_control);
    options_->add("dt_factor", opt_.dt_factor);
    auto* packed =
        sub.add_flag("--packed-lattice-start", opt_.packed_lattice_start,
                     "Start the annulus cases as the element scenes do (lattice, packed) instead of on rings");
    sub.add_option("--lattice-min-wall-distance-over-dx", opt_.lattice_min_wall_distance_over_dx,
                   "With --packed-lattice-start: drop lattice points closer than this to a wall [dx] (0.5: the element "
                   "scenes' old start)")
        ->check(check::InRange(0.0, 1.0))
        ->needs(packed);
    sub.add_option("--pbg-over-rho-c2", opt_.background_pressure_over_rho_c2,
                   "With --packed-lattice-start: background pressure / (rho c^2) [-] (0.0035: 1400 Pa in an element "
                   "scene, 0.0125: 5000 Pa)")
        ->check(check::InRange(0.0, 0.1))
        ->needs(packed);
    sub.add_flag("--hold-free-volume", opt_.hold_volume,
                 "With --packed-lattice-start: particle mass rho0 V / N and sum m/rho held at V, as the element option")
        ->needs(packed);
    sub.add_option("--gap-over-dx", opt_.gap_over_dx, "Gap width of a single gap_* case [dx]")
        ->check(check::InRange(0.1, 8.0));
    options_->add("gap_model", opt_.gap.enabled);
    options_->add("gap_threshold_over_dx", opt_.gap.threshold_over_dx);
    options_->add("kernel", kernel_);
    sub.add_option("--tolerance", tolerance_,
                   "Judge every result against this largest relative error, in place of the cases' own tolerances [-]")
        ->check(check::Positive);
    sub.add_option("-o,--output", out_, "Output folder (default out/validate)")->check(check::OutputFolder);
  }

  int run(const Context& ctx) override {
    ensure_mpi();
    const bool prints = is_output_rank();
    opt_.kernel = sph::kernel_from_name(kernel_);
    std::vector<std::string> cases = case_.empty() ? sph::validation_cases() : std::vector<std::string>{case_};
    nlohmann::json out = nlohmann::json::array();
    if (!json_ && prints)
      std::printf("%-36s %14s %14s %10s %9s %9s %8s %10s %12s\n", "case", "measured", "exact", "rel_error", "tolerance",
                  "particles", "steps", "seconds", "psteps/s");
    int failed = 0;
    std::vector<sph::ValidationResult> results;
    for (const auto& c : cases) {
      for (auto r : sph::run_validation(c, opt_)) {
        if (tolerance_ > 0.0) r.tolerance = tolerance_;
        failed += r.passed() ? 0 : 1;
        if (json_) {
          out.push_back({{"case", r.name}, {"measured", r.measured}, {"exact", r.exact}, {"rel_error", r.rel_error},
                         {"tolerance", r.tolerance}, {"passed", r.passed()},
                         {"quantity", r.quantity}, {"particles", r.particles}, {"steps", r.steps},
                         {"seconds", r.seconds}, {"particle_steps_per_s", r.particle_steps_per_s},
                         {"pair_interactions_per_s", r.pairs_per_s}, {"settled", r.settled},
                         {"startup_residual", r.startup_residual}});
        } else if (prints) {
          const std::string judged = r.tolerance > 0.0 ? fmt::format("{:.3g}{}", r.tolerance, r.passed() ? "" : " FAIL")
                                                         : std::string("-");
          std::printf("%-36s %14.6e %14.6e %10.3e %9s %9ld %8ld %10.2f %12.3e\n", r.name.c_str(), r.measured, r.exact,
                      r.rel_error, judged.c_str(), r.particles, r.steps, r.seconds, r.particle_steps_per_s);
          std::fflush(stdout);
          spdlog::debug("{}: {}; {:.3e} pair interactions/s", r.name, r.quantity, r.pairs_per_s);
        }
        if (!r.settled && prints)
          spdlog::warn("{}: not settled: {:.0f} % of the start-up transient was left when the averaging began, so the "
                       "error is against a steady flow not yet reached; a longer run (--viscous-times) settles",
                       r.name, 100.0 * r.startup_residual);
        results.push_back(std::move(r));
      }
    }
    // The folder is made once every case has run, so a run stopped by an error leaves nothing behind.
    RunFolder folder(out_.empty() ? default_output_dir("validate", "") : std::filesystem::path(out_), "validate",
                     ctx.command_line);
    sph::write_validation_table(folder, results);
    sph::write_convergence_plot(folder, results);
    folder.finish(inputs(cases), {{"results", results.size()}, {"failed", failed}});
    if (json_ && prints) std::cout << out.dump(2) << "\n";
    if (failed > 0 && prints) spdlog::error("{} result(s) outside their tolerance", failed);
    return failed > 0 ? 1 : 0;
  }

 private:
  nlohmann::json inputs(const std::vector<std::string>& cases) const {
    return {{"cases", cases},
            {"resolution", opt_.resolution},
            {"viscous_times", opt_.viscous_times},
            {"kernel", kernel_},
            {"wall_beta_max", opt_.wall_beta_max},
            {"repulsion_r0_over_dx", opt_.repulsion_r0_over_dx},
            {"density_diffusion_delta", opt_.density_diffusion_delta},
            {"sound_speed_m_s", opt_.sound_speed},
            {"shifting_speed_m_s", opt_.shifting_speed},
            {"tensile_instability_control", opt_.tensile_instability_control},
            {"dt_factor", opt_.dt_factor},
            {"packed_lattice_start", opt_.packed_lattice_start},
            {"lattice_min_wall_distance_over_dx", opt_.lattice_min_wall_distance_over_dx},
            {"background_pressure_over_rho_c2", opt_.background_pressure_over_rho_c2},
            {"hold_volume", opt_.hold_volume},
            {"gap_over_dx", opt_.gap_over_dx},
            {"gap_model", opt_.gap.enabled ? sph::gap_model_json(opt_.gap) : nlohmann::json(nullptr)},
            {"tolerance", tolerance_ > 0.0 ? nlohmann::json(tolerance_) : nlohmann::json(nullptr)}};
  }

  std::string case_, kernel_ = "cubic_spline", out_;
  double tolerance_ = 0.0;
  bool json_ = false;
  sph::ValidationOptions opt_;
  std::optional<ParameterOptions> options_;
};

}  // namespace
TSESIM_REGISTER_COMMAND(
    ValidateCommand, "validate", 30,
    "SPH solver against exact solutions (Poiseuille, Couette, Taylor-Couette, annulus, unresolved gaps)");
}  // namespace tsesim::app
