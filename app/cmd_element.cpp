// tsesim element: one fully filled screw element in SPH (Bauer 2016 §3.3): V*, Δp*, P* and, on request, tracer
// mixing.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <optional>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "app/command.hpp"
#include "app/option_checks.hpp"
#include "app/element_checkpoint_folder.hpp"
#include "app/element_numerics_options.hpp"
#include "app/element_run_options.hpp"
#include "app/parameter_options.hpp"
#include "common/errors.hpp"
#include "common/folder_lock.hpp"
#include "common/output.hpp"
#include "common/parallel.hpp"
#include "sph/diagnostics/section_average_plot.hpp"
#include "sph/diagnostics/segregation_plot.hpp"
#include "sph/diagnostics/series_plot.hpp"
#include "sph/diagnostics/tracer_snapshots.hpp"
#include "sph/scene/element_report.hpp"
#include "sph/scene/element_frames.hpp"

namespace tsesim::app {
namespace {

namespace fs = std::filesystem;

// ParaView frames of the particles and screws every `interval` seconds of simulated time. They are too big to keep in
// memory, so they go during the run into a hidden folder beside the output folder, which becomes <out>/particles
// once the run folder exists; a run stopped by the guard (an exception) leaves nothing behind.
class ParticleFrames {
 public:
  ParticleFrames(const fs::path& out, double interval, sph::ElementFrames writer)
      : writer_(std::move(writer)), interval_(interval) {
    fs::path dir = fs::absolute(out).lexically_normal();
    if (dir.filename().empty()) dir = dir.parent_path();
    staging_ = dir.parent_path() / fmt::format(".{}.particles.tmp{}", dir.filename().string(), ::getpid());
    if (!is_output_rank()) return;
    std::error_code ec;
    fs::remove_all(staging_, ec);
    fs::create_directories(staging_, ec);
    if (ec) throw InputError(fmt::format("--vtp-every-rev: cannot create {}: {}", staging_.string(), ec.message()));
  }
  ParticleFrames(const ParticleFrames&) = delete;
  ParticleFrames& operator=(const ParticleFrames&) = delete;
  ~ParticleFrames() {
    std::error_code ec;
    if (!moved_ && is_output_rank()) fs::remove_all(staging_, ec);
  }

  void observe(const sph::Simulation& sim) {
    if (sim.time() < next_) return;
    next_ += interval_;
    const std::size_t k = times_.size();
    times_.push_back(sim.time());
    if (!is_output_rank()) return;
    write_file_atomic(staging_ / sph::particles_frame_name(k), writer_.particles_vtp(sim));
    write_file_atomic(staging_ / sph::screws_frame_name(k), writer_.screws_vtp(sim.time()));
  }

  // Adds the barrel and particles.pvd and moves the frames to <folder>/particles, replacing those of an earlier run
  // there.
  void move_into(RunFolder& folder) {
    const std::string pvd = sph::kElementFramesPvd;
    if (is_output_rank()) {
      write_file_atomic(staging_ / sph::kBarrelVtp, writer_.barrel_vtp());
      write_file_atomic(staging_ / pvd, sph::ElementFrames::pvd_text(times_));
      std::error_code ec;
      fs::remove_all(folder.path("particles"), ec);
      fs::rename(staging_, folder.path("particles"), ec);
      if (ec) throw std::runtime_error(fmt::format("cannot move {} to {}: {}", staging_.string(),
                                                   folder.path("particles").string(), ec.message()));
    }
    moved_ = true;
    for (std::size_t k = 0; k < times_.size(); ++k) {
      folder.record("particles/" + sph::particles_frame_name(k));
      folder.record("particles/" + sph::screws_frame_name(k));
    }
    folder.record(std::string("particles/") + sph::kBarrelVtp);
    folder.record("particles/" + pvd);
  }

 private:
  sph::ElementFrames writer_;
  fs::path staging_;
  double interval_, next_ = 0.0;
  std::vector<double> times_;
  bool moved_ = false;
};

class ElementCommand : public Command {
 public:
  void configure(CLI::App& sub) override {
    sub_ = &sub;
    sub.add_option("element", element_, "Element config: <machine>/<ID> (configs/elements) or a path")->required();
    sub.add_option("--fz", o_.fz, "Opposing specific body force f_z [m/s^2] (Delta p = L rho f_z)")
        ->check(check::Finite);
    sub.add_option("--speed-rpm", speed_rpm_, "Screw speed n [1/min]")->check(check::Positive);
    options_.emplace(sub);
    options_->add("density_kg_m3", o_.density);
    options_->add("h_over_dx", o_.h_over_dx);
    add_element_run_options(*options_, sub, run_targets());
    add_numerics_option(sub, numerics_, kElementNumericsHelp);
    sub.add_option("--packing-steps", o_.packing_steps,
                   "Steps of packing the start against the walls at rest before the flow (0: none)")
        ->check(check::NonNegative);
    sub.add_option("--packing-pressure-Pa", o_.packing_pressure, "Constant pressure that packs the start [Pa]")
        ->check(check::Positive);
    sub.add_option("--start-density-ratio", o_.initial_density_ratio,
                   "rho_init/rho0 of a dense initial lattice (0: plain lattice at dx; <0: Bauer 2016 Table 3.2 "
                   "rho_0 / rho)")
        ->check(check::Finite);
    add_element_numerics_options(sub, cell_mm_, "the full element with --mixing", c_);
    options_->add("dt_s", o_.fixed_dt);
    options_->add("kernel", kernel_);
    options_->add("wall_table_spacing_over_dx", o_.wall_table_spacing_over_dx);
    options_->add("neighbour_skin_over_h", o_.neighbour_skin_over_h);
    sub.add_option("--min-rev", c_.min_revolutions, "Revolutions at least before stopping on convergence")
        ->check(check::NonNegative);
    sub.add_flag("--mixing", c_.mixing, "Set axial, cross and quarter tracers and sample their segregation");
    sub.add_option("--segregation-samples-per-rev", c_.segregation_samples_per_revolution,
                   "Segregation samples per revolution after the tracers are set")
        ->check(check::InRange(1, 100000));
    sub.add_option("--vtp-every-rev", vtp_every_rev_,
                   "ParaView files every this many revolutions: particles and screws (.vtp), the barrel and one "
                   ".pvd in <output>/particles (0: none)")
        ->check(check::NonNegative);
    checkpoint_opt_ =
        sub.add_option("--checkpoint-min", checkpoint_min_,
                       "Write a checkpoint every this many minutes of wall time into .<output>.checkpoint/ "
                       "beside the output folder, and resume from it when the same run is started again "
                       "(0: none; default none with --vtp-every-rev)")
            ->check(check::NonNegative);
    sub.add_option("-o,--output", out_, "Run folder (default out/element-<ID>-fz<f_z>)")->check(check::OutputFolder);
  }

  int run(const Context& ctx) override {
    ensure_mpi();
    // Frames written before a kill would be lost on resuming, so the two are not asked for together.
    if (vtp_every_rev_ > 0 && checkpoint_opt_->count() && checkpoint_min_ > 0)
      throw InputError("--checkpoint-min: a resumed run cannot restore the ParaView frames of --vtp-every-rev; "
                       "give one of the two");
    const auto g = geometry::ElementGeometry::load(element_);
    apply_numerics(sph::load_numerics_preset(numerics_), g.element().type);
    o_.speed_rps = speed_rpm_ / 60.0;
    o_.dx = dx_mm_ * 1e-3;
    o_.kernel = sph::kernel_from_name(kernel_);
    c_.box_m = box_mm_ * 1e-3;
    o_.cell_length = cell_mm_ > 0 ? cell_mm_ * 1e-3 : (c_.mixing ? g.derived().length : 0.0);
    c_.section_average = true;
    const std::string id = g.element().name;
    // The folder is made once the run has finished, so a run stopped by the guard leaves nothing behind.
    const fs::path out =
        out_.empty() ? default_output_dir("element", fmt::format("{}-fz{:g}", id, o_.fz)) : fs::path(out_);
    // One writer: a second run into this folder (and its checkpoint folder beside it) is refused before any work,
    // the packing of the start included.
    hold_folder_lock(out, "output folder");
    if (is_output_rank()) remove_stray_temporaries(fs::absolute(out).lexically_normal().parent_path());
    auto scene = sph::make_element_scene(g, o_);
    sph::Simulation sim(scene.setup);
    spdlog::info("{}: {} particles, dx = {:.4g} mm, cell {:.4g} mm, dt = {:.3g} s, p_bg = {:g} Pa{}", id,
                 sim.particles().size(), scene.dx * 1e3, scene.cell_length * 1e3, sim.dt(),
                 scene.setup.fluid.background_pressure, scene.start_from_table ? " (Table 3.2)" : "");
    spdlog::info("start lattice: rho_init/rho0 = {:.4g} at {:.4g} mm, {:.3g} mm or more from the walls",
                 scene.initial_density_ratio, scene.initial_spacing * 1e3, scene.initial_wall_distance * 1e3);

    std::optional<ParticleFrames> frames;
    sph::StepObserver observer;
    if (vtp_every_rev_ > 0) {
      frames.emplace(out, vtp_every_rev_ / o_.speed_rps, sph::ElementFrames(g, scene, c_.mixing));
      observer = [&](const sph::Simulation& s) { frames->observe(s); };
    }
    const auto inputs = sph::element_run_inputs(element_, scene, o_, c_);
    std::optional<ElementCheckpointFolder> checkpoints;
    sph::ElementCheckpointing ck;
    if (!frames && checkpoint_min_ > 0) {
      checkpoints.emplace(out, inputs);
      ck = {checkpoints->dir(), checkpoint_min_ * 60.0};
    }
    const auto r = [&] {
      try {
        return sph::run_element(sim, scene, g, o_, c_, observer, ck);
      } catch (const UnstableRunError&) {
        // Resumed, a guard stop would only repeat itself.
        if (checkpoints) checkpoints->forget();
        throw;
      } catch (const InputError&) {
        // Refused before its first step (e.g. by the step estimate): no folder of it is left behind.
        if (checkpoints) checkpoints->forget_unless_resumable();
        throw;
      }
    }();
    write_outputs(out, ctx, frames, scene, g, sim, inputs, r);
    // Only now: a kill while the outputs were written leaves the checkpoint, and the rerun writes them.
    if (checkpoints) checkpoints->forget();
    return 0;
  }

 private:
  void write_outputs(const fs::path& out, const Context& ctx, std::optional<ParticleFrames>& frames,
                     const sph::ElementScene& scene, const geometry::ElementGeometry& g, const sph::Simulation& sim,
                     const nlohmann::json& inputs, const sph::ElementRunResult& r) const {
    const std::string id = g.element().name;
    RunFolder folder(out, "element", ctx.command_line);
    if (frames) frames->move_into(folder);

    diag::write_series_curve(folder, "V_star", {"V*", "dimensionless throughput V* = volume flow / (n D^3)"},
                             o_.speed_rps, r.t, r.v_star, r.v);
    diag::write_series_curve(folder, "P_star", {"P*", "dimensionless power P* = power / (eta n^2 L D^2)"},
                             o_.speed_rps, r.t, r.p_star, r.p);
    const auto summary = sph::element_run_summary(element_, scene, sim, o_, c_, r);
    if (c_.mixing) {
      for (int k = 0; k < 3; ++k) {
        const std::string kind = sph::kTracerKinds[k];
        diag::write_segregation_curve(folder, "segregation_" + kind, kind, r.mixing.N, r.mixing.S[k], r.mixing.fits[k],
                                      r.mixing.last[k].S_random);
      }
      diag::write_tracer_snapshots(folder, r.mixing.snapshots, scene.walls);
    }
    write_section_fields(folder, scene, r);
    folder.write_json("summary.json", summary);
    folder.finish(inputs, summary);
    if (is_output_rank() && summary.contains("warnings"))
      for (const auto& w : summary["warnings"]) spdlog::warn("{}: {}", id, w.get<std::string>());
    if (is_output_rank())
      fmt::print(
          "{}  f_z = {:g} m/s2: V* = {:.5f} ± {:.5f}, dp* = {:.4g}, P* = {:.4g} ± {:.3g}  ({}, {:.2f} rev, {:.0f} s)\n",
          id, o_.fz, summary["V_star"].get<double>(), r.v.average.stderr_mean, r.dp_star,
          summary["P_star"].get<double>(), r.p.average.stderr_mean, r.stop_reason, r.revolutions, r.wall_seconds);
  }

  void write_section_fields(RunFolder& folder, const sph::ElementScene& scene, const sph::ElementRunResult& r) const {
    if (!r.section) return;
    const auto& m = *r.section;
    const double n = o_.speed_rps;
    const std::string window =
        r.section_over_window
            ? fmt::format("{} sample(s) in the averaging window {:.3g}-{:.3g} rev", m.samples, m.t_begin * n,
                          m.t_end * n)
            : fmt::format("{} sample(s) {:.3g}-{:.3g} rev (the averaging window holds no whole block of them)",
                          m.samples, m.t_begin * n, m.t_end * n);
    const double z0 = r.section_plane_z;
    diag::write_section_average(folder, m, diag::element_section_outlines(scene.walls, z0, r.section_plane_time), z0,
                                window);
  }

  // The same settings as `calibrate` where no option is given, so that one element run reproduces a library point.
  void apply_numerics(const sph::NumericsPreset& preset, geometry::ElementType type) {
    options_->apply(preset.values);
    const auto spin_up = preset.spin_up(type);
    if (!spin_up) return;
    if (sub_->get_option("--spin-up-rev")->count() == 0) c_.spin_up_revolutions = *spin_up;
    if (sub_->get_option("--max-rev")->count() == 0)
      c_.max_revolutions = limit_past_spin_up(c_.max_revolutions, c_.spin_up_revolutions);
  }

  ElementRunTargets run_targets() {
    return {dx_mm_,
            o_.sound_speed,
            o_.viscosity,
            o_.background_pressure,
            o_.hold_free_volume,
            o_.repulsion_r0_over_dx,
            o_.density_diffusion_delta,
            o_.shifting_over_tip_speed,
            o_.tensile_instability_control,
            o_.gap.enabled,
            o_.gap.threshold_over_dx,
            o_.dt_factor,
            o_.max_density_deviation,
            c_.tolerance.relative,
            c_.tolerance.absolute,
            c_.max_revolutions,
            c_.mixing_revolutions,
            box_mm_,
            c_.tracer_start_revolutions};
  }

  std::string element_, kernel_ = "cubic_spline", out_, numerics_ = "library";
  CLI::App* sub_ = nullptr;
  std::optional<ParameterOptions> options_;
  sph::ElementRunOptions o_;
  sph::ElementRunControl c_;
  // The element run's own defaults, as calibrate's.
  double speed_rpm_ = sph::ElementRunOptions{}.speed_rps * 60.0, dx_mm_ = sph::ElementRunOptions{}.dx * 1e3;
  double box_mm_ = sph::ElementRunControl{}.box_m * 1e3;
  double cell_mm_ = 0.0, vtp_every_rev_ = 0.0, checkpoint_min_ = 10.0;
  CLI::Option* checkpoint_opt_ = nullptr;
};

}  // namespace
TSESIM_REGISTER_COMMAND(ElementCommand, "element", 40, "SPH of one fully filled screw element: V*, dp*, P*, mixing");
}  // namespace tsesim::app
