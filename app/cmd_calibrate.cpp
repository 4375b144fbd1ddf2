// tsesim calibrate: the SPH calibration campaign of a machine's elements and the element library it
// gives: operating points per element (calib/campaign_plan), runs cached and resumed (calib/run_cache), spread over
// MPI ranks under mpirun, characteristic fits, left-handed twins by mirror symmetry, plots, and the library written
// atomically once the 1-D model's loader accepts it.
#include <filesystem>
#include <numbers>
#include <optional>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include "app/calibrate_results.hpp"
#include "app/command.hpp"
#include "app/element_numerics_options.hpp"
#include "app/element_overrides.hpp"
#include "app/element_run_options.hpp"
#include "app/option_checks.hpp"
#include "app/parameter_options.hpp"
#include "calib/calibration_plots.hpp"
#include "calib/element_point_runner.hpp"
#include "calib/element_selection.hpp"
#include "calib/library_trends.hpp"
#include "calib/library_writer.hpp"
#include "calib/mirror.hpp"
#include "calib/numerical_error.hpp"
#include "common/config.hpp"
#include "common/errors.hpp"
#include "common/folder_lock.hpp"
#include "common/output.hpp"
#include "common/parallel.hpp"
#include "tsesim_version.hpp"

namespace tsesim::app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A config document as read (and recorded for run.json) by the shared loader.
json read_json(const fs::path& p) { return config::load(p).raw(); }

// The run caches read beneath the campaign's own, as the library records them (relative to the library file).
json cache_read_only(const std::vector<fs::path>& dirs, const fs::path& library) {
  json out = json::array();
  for (const auto& d : dirs) out.push_back(calib::path_from_library(d, library));
  return out;
}

class CalibrateCommand : public Command {
 public:
  void configure(CLI::App& sub) override {
    sub_ = &sub;
    add_campaign_options(sub);
    add_numerics_options(sub);
    add_plan_options(sub);
    add_run_length_options(sub);
    add_library_options(sub);
  }

  int run(const Context& ctx) override {
    ensure_mpi();
    // Each rank runs whole element simulations of its own (calib/campaign.hpp).
    if (mpi_size() > 1) set_solver_communicator(MPI_COMM_SELF);
    apply_numerics();
    apply_quick();
    const CampaignRequest request = resolve_request();
    const ElementPlans plans = plan_elements(request);
    log_campaign(request, plans);
    const auto results = run_element_points(request, plans);
    const ElementFits fits = fit_elements(plans, results);
    const LibraryContents library =
        assemble_library(request.sel, plans, fits, request.root / "elements" / machine_);
    const bool written = write_outputs(ctx, request, plans, fits, library);
    return campaign_status(fits, library, written);
  }

 private:
  // Machine, elements and where the runs, the plots and the library go.
  void add_campaign_options(CLI::App& sub) {
    sub.add_option("--machine", machine_, "Machine (configs/machines/<name>.json), e.g. nano16")
        ->required()
        ->check(check::PlainName);
    sub.add_option("--elements", elements_,
                   "Elements to calibrate, comma separated; <ID>-LH is derived from <ID> by mirror symmetry (default: "
                   "the machine's whole catalog); the --element-* settings of other elements are ignored")
        ->delimiter(',');
    sub.add_option("--cache", cache_,
                   "Folder the finished runs go to (default out/runs/<machine>; with --quick <run folder>/runs); the "
                   "shipped runs, configs/library/runs/<machine>, are read beneath it and never written unless named "
                   "here")
        ->check(check::OutputFolder);
    sub.add_option("--checkpoint-min", checkpoint_min_,
                   "A run writes a checkpoint every this many minutes of wall time into <cache>/partial/, and a "
                   "later campaign with the same request resumes it; 0: none")
        ->check(check::NonNegative)
        ->capture_default_str();
    sub.add_option("-o,--run-dir", run_dir_,
                   "Run folder: plots, run.json and the library (default out/calibrate-<machine>, "
                   "out/calibrate-<machine>-quick with --quick)")
        ->check(check::OutputFolder);
    sub.add_option("--output", output_, "Library file (default <run folder>/library.json); an existing one is "
                                        "replaced only with --replace-library");
  }

  // The element runs' numerics and their per-element settings.
  void add_numerics_options(CLI::App& sub) {
    sub.add_option("--element-dx-mm", element_args_.dx_mm,
                   "Spacing of one element, ID=MM (repeatable), e.g. C15-SG=0.10");
    options_.emplace(sub);
    add_element_run_options(*options_, sub, run_targets());
    add_numerics_option(sub, numerics_, kElementNumericsHelp);
    sub.add_option("--element-pbg-Pa", element_args_.pbg_Pa,
                   "Background pressure of one element, ID=PA (repeatable), e.g. K60=5000");
    sub.add_option("--element-repulsion-r0-over-dx", element_args_.r0_over_dx,
                   "Range of the wall repulsion / dx of one element, ID=R (repeatable), e.g. K60=0.125");
  }

  // How many operating points an element's plan has, and how far they reach.
  void add_plan_options(CLI::App& sub) {
    sub.add_option("--points", points_,
                   "Operating points per element (at least 3 for a conveying element, 2 for a flow-neutral one)")
        ->check(check::InRange(2, 20));
    sub.add_option("--element-points", element_args_.points,
                   "Operating points of one element, ID=N (repeatable), e.g. K60=2");
    sub.add_option("--element-extra-points", element_args_.extra_points,
                   "Extra points of one element's plan, ID=N (repeatable), e.g. K30=0");
    sub.add_option("--extra-points", extra_points_, "Points a conveying element's plan may add where its line misses "
                                                    "its points by more than their errors")
        ->check(check::InRange(0, 10));
    sub.add_option("--overshoot", overshoot_, "Farthest operating point as a multiple of the back-flow dp* (a "
                                              "conveying element's plan aims beyond back-flow)")
        ->check(check::InRange(1.01, 4.0));
  }

  // How long the characteristic and mixing runs last, and how they start.
  void add_run_length_options(CLI::App& sub) {
    add_element_numerics_options(sub, cell_mm_, "a mixing run takes the full element", control_);
    sub.add_flag("--warm-start,!--no-warm-start", warm_.on,
                 "Start each characteristic run after an element's first from the final flow of its last run (not a "
                 "run input: the cache keys are unchanged, the summary names the source; default with --numerics "
                 "library, so that an element spins up once)");
    sub.add_option("--warm-min-tau", warm_.min_relaxation_times,
                   "Start-up minimum of a warm-started run, in relaxation times tau (a cold start's is --min-tau)")
        ->check(check::Positive);
    sub.add_flag("--mixing", mixing_, "Run each element's mixing run (tracers) unless cached; without it the k values "
                                      "of cached mixing runs are kept");
    sub.add_option("--element-spin-up-rev", element_args_.spin_up_rev,
                   "Spin-up of one element's characteristic runs, ID=REV (repeatable), e.g. K30=0");
    sub.add_option("--element-max-rev", element_args_.max_rev,
                   "Revolution limit of one element's characteristic runs, ID=REV (repeatable), e.g. C15=3 (its mixing "
                   "run keeps --max-rev)");
    sub.add_option("--element-mixing-rev", element_args_.mixing_rev,
                   "Revolutions of one element's mixing run, ID=R (repeatable), e.g. C15=5");
  }

  // What is fitted and written: --quick, the cache alone, partial libraries, numerical errors, the mirror check.
  void add_library_options(CLI::App& sub) {
    sub.add_flag("--quick", quick_, "Coarse and loose, for trying things: the library's numerics at dx 0.4 mm without "
                                    "the spin-up, tol 0.1, 0.5 rev, 3 points, 1 mixing rev; its runs are cached in its "
                                    "run folder, never in the shipped run cache");
    sub.add_flag("--cached-only", cached_only_,
                 "Fit and write from the run cache alone: an element whose plan needs a run that is not cached fails "
                 "(nothing is simulated)");
    sub.add_flag("--partial", partial_, "Write the library even when some elements failed, listing them");
    sub.add_flag("--replace-library", replace_library_,
                 "Replace the library file when it exists (the shipped one included), keeping the previous version "
                 "beside it as <file>.bak; without it an existing library file is never written over");
    sub.add_option("--numerical-error", numerical_error_,
                   "Convergence study of one element (the convergence.json of tsesim convergence; repeatable): each "
                   "coefficient of the element gets a numerical error beside its statistical one, from the study's "
                   "series of the element's numerics at the library's spacing (its nearest within 5 %); elements "
                   "without a study are marked as not estimated, a mirrored twin takes its twin's");
    sub.add_flag("--check-mirror", check_mirror_, "Also simulate each requested -LH element that has a config and "
                                                  "compare it with its mirrored twin");
  }

  // Where the campaign reads and writes, the elements it calibrates and the convergence studies it attaches.
  struct CampaignRequest {
    fs::path root;                     // the config folder
    std::vector<std::string> catalog;  // the machine's elements
    calib::ElementSelection sel;
    fs::path run_dir, output;  // the run folder and the library file
    fs::path cache_dir, shipped_cache;
    std::vector<fs::path> cache_below;  // the run caches read beneath cache_dir
    std::vector<calib::ConvergenceStudyFile> studies;
  };

  // The spin-up and revolution limit of an element's characteristic runs.
  struct CharacteristicRevolutions {
    double spin_up = 0.0, limit = 0.0;
  };

  CampaignRequest resolve_request() const {
    CampaignRequest r;
    r.root = config::config_root();
    r.catalog = calib::machine_catalog(r.root, machine_);
    r.sel = calib::select_elements(elements_.empty() ? r.catalog : elements_, r.catalog, check_mirror_);
    const std::string tag = machine_ + (quick_ ? "-quick" : "");
    r.run_dir = run_dir_.empty() ? default_output_dir("calibrate", tag) : fs::path(run_dir_);
    r.output = output_.empty() ? r.run_dir / kLibraryFile : fs::path(output_);
    r.shipped_cache = r.root / "library" / "runs" / machine_;
    r.cache_dir = !cache_.empty() ? fs::path(cache_)
                  : quick_        ? r.run_dir / "runs"
                                  : fs::path("out") / "runs" / machine_;
    // The shipped runs are read beneath the campaign's own cache (a quick campaign's numerics match none of them).
    std::error_code same_ec;
    if (!quick_ && !fs::equivalent(r.cache_dir, r.shipped_cache, same_ec)) r.cache_below.push_back(r.shipped_cache);
    if (quick_) refuse_shipped_targets(r);
    calib::require_library_target(r.output, replace_library_, output_.empty() ? "-o" : "--output");
    r.studies = read_studies(r.sel);
    return r;
  }

  // A quick library is no calibrated one, and its runs are not the shipped numerics'.
  void refuse_shipped_targets(const CampaignRequest& r) const {
    const fs::path shipped_library = r.root / "library" / (machine_ + ".json");
    if (fs::weakly_canonical(r.output) == fs::weakly_canonical(shipped_library))
      throw InputError(fmt::format("--quick never writes the shipped library {}", shipped_library.string()));
    if (fs::weakly_canonical(r.cache_dir) == fs::weakly_canonical(r.shipped_cache))
      throw InputError(fmt::format("--quick never writes into the shipped run cache {}", r.shipped_cache.string()));
  }

  // The --numerical-error studies, checked against the library's elements fitted from their own runs.
  std::vector<calib::ConvergenceStudyFile> read_studies(const calib::ElementSelection& sel) const {
    std::vector<calib::ConvergenceStudyFile> studies;
    for (const auto& f : numerical_error_) studies.push_back(calib::read_convergence_study(f));
    std::vector<std::string> own_runs;  // not mirrored
    for (const auto& id : sel.library)
      if (!sel.mirrored_from.count(id)) own_runs.push_back(id);
    calib::check_studies(studies, machine_, own_runs);
    return studies;
  }

  ElementPlans plan_elements(const CampaignRequest& request) const {
    const ElementOverrides overrides = parse_element_overrides(element_args_);
    ElementPlans plans;
    for (const auto& id : request.sel.simulate) add_element_plan(id, overrides, plans);
    check_idle_overrides(request, overrides);
    return plans;
  }

  void add_element_plan(const std::string& id, const ElementOverrides& overrides, ElementPlans& plans) const {
    const std::string ref = machine_ + "/" + id;
    auto g = geometry::ElementGeometry::load(ref);
    const sph::ElementRunOptions o = element_run_options(id, overrides);
    plans.tasks.push_back(element_task(id, g, o, overrides));
    plans.configs.push_back(read_json(config::resolve(ref, "elements")));
    const CharacteristicRevolutions rev = characteristic_revolutions(id, g.element().type, overrides);
    plans.characteristic_runs[id] = {{"spin_up_rev", rev.spin_up}, {"max_rev", rev.limit}};
    plans.setups.push_back({ref, std::move(g), o, optional_at(overrides.mixing_rev, id), rev.spin_up, rev.limit});
  }

  sph::ElementRunOptions element_run_options(const std::string& id, const ElementOverrides& overrides) const {
    sph::ElementRunOptions o;
    o.sound_speed = sound_speed_;
    o.viscosity = viscosity_;
    o.repulsion_r0_over_dx = value_at(overrides.r0_over_dx, id, repulsion_r0_);
    o.background_pressure = value_at(overrides.pbg_Pa, id, pbg_);
    o.max_density_deviation = max_density_deviation_;
    o.hold_free_volume = hold_free_volume_;
    o.density_diffusion_delta = diffusion_;
    o.shifting_over_tip_speed = shifting_;
    o.tensile_instability_control = tensile_control_;
    o.gap = gap_;
    o.dx = value_at(overrides.dx_mm, id, dx_mm_) * 1e-3;
    o.dt_factor = dt_factor_;
    o.cell_length = cell_mm_ * 1e-3;
    return o;
  }

  calib::ElementTask element_task(const std::string& id, const geometry::ElementGeometry& g,
                                  const sph::ElementRunOptions& o, const ElementOverrides& overrides) const {
    const auto& e = g.element();
    const bool neutral = calib::is_flow_neutral(
        e.type == geometry::ElementType::conveying ? calib::ElementKind::conveying : calib::ElementKind::kneading,
        e.stagger * 180.0 / std::numbers::pi, g.machine().flights);
    const double dp_star_per_fz = o.density * g.machine().barrel_bore / (o.viscosity * o.speed_rps);
    return {id,
            neutral,
            calib::estimated_conductance(g),
            dp_star_per_fz,
            mixing_,
            static_cast<int>(value_at(overrides.points, id, 0)),
            static_cast<int>(value_at(overrides.extra_points, id, -1)),
            !cached_only_};
  }

  CharacteristicRevolutions characteristic_revolutions(const std::string& id, geometry::ElementType type,
                                                       const ElementOverrides& overrides) const {
    const double spin_up = overrides.spin_up_rev.count(id) ? overrides.spin_up_rev.at(id)
                           : spin_up_by_type_              ? *preset_.spin_up(type)
                                                           : control_.spin_up_revolutions;
    const double limit = value_at(overrides.max_rev, id, characteristic_limit(spin_up));
    if (spin_up > 0.0 && spin_up >= limit)
      throw InputError(fmt::format("{}: a spin-up of {:g} rev (--spin-up-rev, --element-spin-up-rev) is not below "
                                   "its revolution limit of {:g} (--max-rev, --element-max-rev): its runs would end "
                                   "before averaging anything",
                                   id, spin_up, limit));
    return {spin_up, limit};
  }

  // The library's command with --elements narrowed to a few reruns them: the other elements' settings are then
  // idle, but a name the machine lacks is a typo.
  void check_idle_overrides(const CampaignRequest& request, const ElementOverrides& overrides) const {
    const auto& simulated = request.sel.simulate;
    for (const auto& [option, of] : overrides.by_option())
      for (const auto& [id, unused] : *of) {
        if (std::find(simulated.begin(), simulated.end(), id) != simulated.end()) continue;
        if (std::find(request.catalog.begin(), request.catalog.end(), id) == request.catalog.end())
          throw InputError(fmt::format("{} {}: {} has no such element (its catalog: {})", option, id, machine_,
                                       fmt::join(request.catalog, ", ")));
        if (is_output_rank()) spdlog::info("{} {}: ignored, the element is not simulated in this campaign", option, id);
      }
  }

  void log_campaign(const CampaignRequest& request, const ElementPlans& plans) const {
    if (!is_output_rank()) return;
    if (!plans.setups.empty()) warn_unless_creeping(plans.setups.front());
    const std::string below =
        request.cache_below.empty() ? "" : fmt::format(" over the shipped runs {}", request.shipped_cache.string());
    spdlog::info("calibrating {} ({} simulated: {}) on {} rank(s); cache {}{}", fmt::join(request.sel.library, ", "),
                 request.sel.simulate.size(), fmt::join(request.sel.simulate, ", "), mpi_size(),
                 request.cache_dir.string(), below);
  }

  // Bauer 2016 §2.3: the characteristics are those of creeping flow, which holds for Re_E <= 10.
  void warn_unless_creeping(const calib::ElementRunSetup& setup) const {
    const auto& o = setup.options;
    const double D = setup.geometry.machine().barrel_bore;
    const double re = o.speed_rps * D * D * o.density / o.viscosity;
    if (re > 10.0)
      spdlog::warn("Re_E = n D^2 rho/eta = {:.3g} > 10 on {}: the runs are not creeping flow (Bauer 2016 §2.3); raise "
                   "--viscosity-Pa-s to {:.3g} or more", re, machine_, o.speed_rps * D * D * o.density / 10.0);
  }

  sph::ElementRunControl campaign_control() const {
    sph::ElementRunControl control = control_;
    control.tolerance.relative = tol_;
    control.tolerance.absolute = tol_abs_vstar_;
    control.max_revolutions = max_rev_;
    control.mixing_revolutions = mixing_rev_;
    control.tracer_start_revolutions = tracer_start_rev_;
    control.box_m = box_mm_ * 1e-3;
    return control;
  }

  calib::PlanRule plan_rule() const {
    calib::PlanRule rule;
    rule.points = points_;
    rule.overshoot = overshoot_;
    rule.extra_points = extra_points_;
    return rule;
  }

  std::vector<calib::ElementCampaign> run_element_points(const CampaignRequest& request,
                                                         const ElementPlans& plans) const {
    const sph::ElementRunControl control = campaign_control();
    // One campaign per cache and run folder, the inputs checked: a second one is refused at once, before any run.
    hold_folder_lock(request.run_dir, "output folder");
    if (!cached_only_) hold_folder_lock(request.cache_dir, "run cache");
    if (is_output_rank()) remove_stray_temporaries(request.cache_dir);
    const calib::PointCheckpoints checkpoints{checkpoint_min_ > 0 ? request.cache_dir / "partial" : fs::path(),
                                              60.0 * checkpoint_min_};
    calib::ElementPointRunner runner(plans.setups, control, checkpoints, warm_);
    const calib::RankLayout ranks{mpi_rank(), mpi_size(), allgather_strings};
    return calib::run_campaign(plans.tasks, plan_rule(), calib::RunCache(request.cache_dir, request.cache_below),
                               runner.runner(), ranks);
  }

  // The plots of the fitted elements, the library where it is to be written, and run.json; whether it was written.
  bool write_outputs(const Context& ctx, const CampaignRequest& request, const ElementPlans& plans,
                     const ElementFits& fits, const LibraryContents& library) const {
    std::vector<calib::CalibratedElement> plotted;
    for (const auto& [id, e] : fits.done) plotted.push_back(e);
    RunFolder folder(request.run_dir, "calibrate", ctx.command_line);
    calib::write_calibration_plots(folder, plotted);
    const bool write = !library.elements.empty() && (library.missing.empty() || partial_);
    if (write) write_library_file(ctx, request, plans, library, folder);
    folder.finish(run_inputs(request, plans),
                  {{"library_written", write}, {"missing", library.missing}, {"failures", fits.failures}});
    return write;
  }

  // The library, with the numerical errors of the studies, written (and its table printed) by the output rank.
  void write_library_file(const Context& ctx, const CampaignRequest& request, const ElementPlans& plans,
                          const LibraryContents& library, RunFolder& folder) const {
    json lib = calib::library_json(plans.setups.front().geometry.machine(), library.elements,
                                   library_provenance(ctx, request, library.missing));
    if (!request.studies.empty()) calib::attach_numerical_errors(lib, request.studies, request.output);
    if (!is_output_rank()) return;
    if (replace_library_) calib::back_up_library(request.output);
    calib::write_library(request.output, lib);
    if (fs::weakly_canonical(request.output) == fs::weakly_canonical(folder.path(kLibraryFile)))
      folder.record(kLibraryFile);
    std::fputs(calib::library_table(lib).c_str(), stdout);
    spdlog::info("wrote {}{}", request.output.string(),
                 library.missing.empty() ? ""
                                         : fmt::format(" WITHOUT {} (--partial)", fmt::join(library.missing, ", ")));
  }

  json library_provenance(const Context& ctx, const CampaignRequest& request,
                          const std::vector<std::string>& missing) const {
    json prov{{"command_line", ctx.command_line},
              {"tsesim_version", kVersion},
              {"git_revision", kGitRevision},
              {"date_utc", utc_now_iso()},
              {"cache", calib::path_from_library(request.cache_dir, request.output)},
              {"cache_read_only", cache_read_only(request.cache_below, request.output)},
              {"mpi_ranks", mpi_size()},
              {"quick", quick_}};
    if (!missing.empty()) prov["missing"] = missing;
    if (quick_) prov["note"] = "QUICK calibration (coarse, loose): for trying things, not a calibrated library";
    return prov;
  }

  // The resolved inputs of run.json.
  json run_inputs(const CampaignRequest& request, const ElementPlans& plans) const {
    return {{"machine", machine_}, {"elements", request.sel.library}, {"simulated", request.sel.simulate},
            {"cache", request.cache_dir.string()}, {"output", request.output.string()}, {"quick", quick_},
            {"numerics", numerics_}, {"dx_mm", dx_mm_}, {"sound_speed_m_s", sound_speed_},
            {"viscosity_Pa_s", viscosity_}, {"repulsion_r0_over_dx", repulsion_r0_}, {"pbg_Pa", pbg_},
            {"max_density_deviation", max_density_deviation_}, {"hold_free_volume", hold_free_volume_},
            {"density_diffusion_delta", diffusion_}, {"shifting_over_tip_speed", shifting_},
            {"tensile_instability_control", tensile_control_},
            {"gap_model", gap_.enabled ? sph::gap_model_json(gap_) : nlohmann::json(false)},
            {"dt_factor", dt_factor_}, {"cell_length_mm", cell_mm_},
            {"tol", tol_}, {"tol_abs_vstar", tol_abs_vstar_}, {"max_rev", max_rev_},
            {"spin_up_rev", control_.spin_up_revolutions}, {"characteristic_runs", plans.characteristic_runs},
            {"min_tau", control_.min_relaxation_times}, {"window_tau", control_.window_relaxation_times},
            {"warm_start", warm_.on}, {"warm_min_tau", warm_.min_relaxation_times},
            {"points", points_}, {"overshoot", overshoot_}, {"extra_points", extra_points_},
            {"element_points", element_args_.points}, {"element_extra_points", element_args_.extra_points},
            {"mixing", mixing_}, {"mixing_rev", mixing_rev_}, {"element_mixing_rev", element_args_.mixing_rev},
            {"element_spin_up_rev", element_args_.spin_up_rev}, {"element_max_rev", element_args_.max_rev},
            {"tracer_start_rev", tracer_start_rev_}, {"box_mm", box_mm_}};
  }

  // The preset's numerics (--numerics, configs/numerics) for the options not given; its spin-up goes by element
  // type, unless --quick, which waits for no drift. The library's warm starts come with them: a spun-up element's
  // later points start from its spun-up flow instead of spinning up again, and without the spin-up they still save a
  // third of the revolutions on C15 (docs/validation.md "Benchmarks").
  bool unset(const char* option) const { return sub_->get_option(option)->count() == 0; }
  void apply_numerics() {
    preset_ = sph::load_numerics_preset(numerics_);
    spin_up_by_type_ = preset_.spin_up_conveying && preset_.spin_up_kneading && unset("--spin-up-rev") && !quick_;
    limit_follows_spin_up_ = unset("--max-rev");
    if (preset_.warm_start && unset("--warm-start")) warm_.on = true;
    options_->apply(preset_.values);
  }
  ElementRunTargets run_targets() {
    return {dx_mm_,     sound_speed_,   viscosity_,           pbg_,       hold_free_volume_, repulsion_r0_,
            diffusion_, shifting_,      tensile_control_,     gap_.enabled, gap_.threshold_over_dx, dt_factor_,
            max_density_deviation_, tol_, tol_abs_vstar_, max_rev_, mixing_rev_, box_mm_, tracer_start_rev_};
  }
  double characteristic_limit(double spin_up) const {
    return limit_follows_spin_up_ ? limit_past_spin_up(max_rev_, spin_up) : max_rev_;
  }

  // --quick is the library's numerics at its dx = 0.4 mm, loose and short and without the spin-up: the cheapest
  // spacing that every NANO16 element has run with. docs/validation.md "Benchmarks" gives what it costs against the
  // library's runs and a finer dx.
  void apply_quick() {
    if (!quick_) return;
    if (unset("--dx-mm")) dx_mm_ = 0.4;
    if (unset("--tol")) tol_ = 0.1;
    if (unset("--max-rev")) max_rev_ = 0.5;
    if (unset("--points")) points_ = 3;
    if (unset("--mixing-rev")) mixing_rev_ = 1.0;
  }

  static constexpr const char* kLibraryFile = "library.json";
  std::string machine_, cache_, output_, run_dir_;
  std::vector<std::string> elements_, numerical_error_;
  ElementOverrideArgs element_args_;
  // The element run's own defaults (Bauer 2016 §3.3.3); apply_numerics replaces those of the library's numerics.
  double dx_mm_ = sph::ElementRunOptions{}.dx * 1e3, sound_speed_ = sph::ElementRunOptions{}.sound_speed,
         viscosity_ = sph::ElementRunOptions{}.viscosity;
  double repulsion_r0_ = sph::ElementRunOptions{}.repulsion_r0_over_dx;
  double diffusion_ = sph::ElementRunOptions{}.density_diffusion_delta;
  double shifting_ = sph::ElementRunOptions{}.shifting_over_tip_speed;
  bool tensile_control_ = false;
  sph::GapModel gap_;
  double pbg_ = sph::ElementRunOptions{}.background_pressure;
  double max_density_deviation_ = sph::ElementRunOptions{}.max_density_deviation;
  bool hold_free_volume_ = false;
  double tol_ = sph::ElementRunControl{}.tolerance.relative, max_rev_ = sph::ElementRunControl{}.max_revolutions;
  double tol_abs_vstar_ = sph::ElementRunControl{}.tolerance.absolute;
  double mixing_rev_ = sph::ElementRunControl{}.mixing_revolutions;
  calib::WarmStarts warm_;
  double tracer_start_rev_ = sph::ElementRunControl{}.tracer_start_revolutions;
  double box_mm_ = sph::ElementRunControl{}.box_m * 1e3;
  double checkpoint_min_ = 10.0;
  double dt_factor_ = sph::ElementRunOptions{}.dt_factor, cell_mm_ = 0.0;
  sph::ElementRunControl control_;  // the clocks of add_element_numerics_options; the rest is set in run()
  int points_ = 4;
  double overshoot_ = calib::PlanRule{}.overshoot;
  int extra_points_ = calib::PlanRule{}.extra_points;
  bool mixing_ = false, quick_ = false, partial_ = false, check_mirror_ = false, cached_only_ = false,
       replace_library_ = false;
  std::string numerics_ = "library";
  sph::NumericsPreset preset_;  // read by apply_numerics
  std::optional<ParameterOptions> options_;
  bool spin_up_by_type_ = false, limit_follows_spin_up_ = false;  // set by apply_numerics
  CLI::App* sub_ = nullptr;  // to tell the options given from the defaults (--numerics, --quick)
};

}  // namespace
TSESIM_REGISTER_COMMAND(CalibrateCommand, "calibrate", 50,
                        "SPH calibration campaign of a machine's elements -> element library");
}  // namespace tsesim::app
