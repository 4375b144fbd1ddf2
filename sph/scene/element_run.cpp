#include "sph/scene/element_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "common/errors.hpp"
#include "sph/diagnostics/dimensionless.hpp"
#include "sph/diagnostics/fast_particles.hpp"
#include "sph/diagnostics/pressure_census.hpp"
#include "sph/diagnostics/wall_proximity.hpp"
#include "sph/scene/element_run_samplers.hpp"
#include "sph/scene/element_run_stages.hpp"

namespace tsesim::sph {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point a) { return std::chrono::duration<double>(Clock::now() - a).count(); }

// Power into the fluid: the wall takes torque T_k about its axis from the fluid, so it gives −T_k ω_k.
template <class Torque>
double screw_power(const Simulation& sim, Torque torque) {
  double p = 0.0;
  const auto& walls = sim.setup().walls;
  for (std::size_t k = 0; k < walls.size(); ++k) p -= torque(k) * walls[k]->angular_speed();
  return p;
}

// A mixing run sets its tracers by twice tracer_start_revolutions at the latest, and then runs mixing_revolutions.
void require_steps_within_limit(const ElementRunContext& x, const Simulation& sim) {
  const ElementRunControl& c = x.c;
  const double longest_rev =
      std::max(c.max_revolutions, c.mixing ? 2.0 * c.tracer_start_revolutions + c.mixing_revolutions : 0.0);
  sim.require_steps_within_limit(longest_rev * x.rev_time,
                                 fmt::format("element {}: {:g} rev at {:g} 1/min", x.element(), longest_rev,
                                             x.o.speed_rps * 60.0));
}

// Sampling of the flow at run time t: V*, P* and its parts, and the density deviation.
void sample_flow(const ElementRunContext& x, const Simulation& sim, double t, ElementRunProgress& run) {
  ElementRunResult& r = run.result;
  run.next_sample += x.clock.sample;
  r.t.push_back(t);
  r.v_star.push_back(diag::throughput_star(x.scene.free_area * sim.mean_velocity().z(), x.scales));
  r.p_star.push_back(diag::power_star(screw_power(sim, [&](std::size_t k) { return sim.wall_torque(k); }), x.scales));
  r.p_star_viscous.push_back(diag::power_star(
      screw_power(sim, [&](std::size_t k) { return sim.wall_torque_parts(k).viscous; }), x.scales));
  r.p_star_background.push_back(diag::power_star(
      screw_power(sim, [&](std::size_t k) { return sim.wall_torque_parts(k).background; }), x.scales));
  run.density_deviation.push_back(sim.max_density_deviation());
  // The guard sees the particles every few steps; a sample from forces gone non-finite between its checks would
  // carry NaN into the averages and the library.
  if (!std::isfinite(r.v_star.back()) || !std::isfinite(r.p_star.back()))
    throw UnstableRunError(fmt::format("element {}: V* = {}, P* = {} at t = {:.6g} s (step {}, dt = {:.4g} s): "
                                       "the flow left its stable limits between two guard checks",
                                       x.element(), r.v_star.back(), r.p_star.back(), t, sim.steps(), sim.dt()));
}

// The debug log's census at each sample: the fast particles, the pressures and the particles near the walls.
class FlowCensus {
 public:
  // The particle count that a layer of half a spacing at the walls holds when it is as full as the bulk.
  FlowCensus(const ElementRunContext& x, const Simulation& sim)
      : on_(spdlog::should_log(spdlog::level::debug)),
        half_layer_particles_(on_ ? diag::near_wall_volume(sim.setup().walls, sim.setup().box, 0.0,
                                                           0.5 * x.scene.dx, 400000) *
                                        static_cast<double>(sim.particles().size()) /
                                        (x.scene.free_area * x.scene.cell_length)
                                  : 0.0) {}

  void log(const ElementRunContext& x, const Simulation& sim, const ElementRunProgress& run, double t) const;

 private:
  bool on_;
  double half_layer_particles_;
};

void FlowCensus::log(const ElementRunContext& x, const Simulation& sim, const ElementRunProgress& run, double t) const {
  if (!on_) return;
  const ElementRunResult& r = run.result;
  const double dx = x.scene.dx;
  // Particles faster than twice the tip speed show the near-wall noise long before the density does.
  const double tip = std::numbers::pi * x.g.machine().barrel_bore * x.o.speed_rps;
  const auto fast = diag::fast_particle_census(sim.particles(), sim.setup().walls, t, 2.0 * tip);
  const auto pressure = diag::pressure_census(sim.particles());
  const auto near = diag::wall_proximity_census(sim.particles(), sim.setup().walls, t, sim.h(), dx);
  spdlog::debug("t = {:.5g} s (step {}): V* = {:.5g}, P* = {:.5g} (viscous {:.5g}; of it p_bg's quadrature {:.4g}), "
                "max |rho/rho0 - 1| = {:.4f}, max |v| = {:.3g} tip speeds; {} particles above 2, at {:.2f} dx "
                "from a wall, |v_n| {:.3g} |v_t| {:.3g} tip speeds; median p {:.0f} Pa, {} particles at p < 0",
                t, sim.steps(), r.v_star.back(), r.p_star.back(), r.p_star_viscous.back(), r.p_star_background.back(),
                run.density_deviation.back(), fast.max_speed / tip, fast.count, fast.mean_wall_distance / dx,
                fast.mean_normal_speed / tip, fast.mean_tangential_speed / tip, pressure.median, pressure.negative);
  spdlog::debug("  near the walls: {} particles within h of two (clearance {:.2f} dx); {} and {} within dx/4 "
                "and dx/2 of one, {:.3f} of a layer as full as the bulk",
                near.in_clearances, near.mean_clearance / dx, near.within_quarter_spacing, near.within_half_spacing,
                static_cast<double>(near.within_half_spacing) / half_layer_particles_);
}

// Mixing: the tracers, set once the flow is steady, then their segregation sampled and their snapshots taken.
class MixingStage {
 public:
  MixingStage(const ElementRunContext& x, const Simulation& sim, ElementRunProgress& run)
      : sampler_(x.scene, x.g, x.c),
        // Slabs one spacing thick either side of the mid cross-section and of the plane y = 0 through both axes.
        snapshots_(x.c.snapshot_revolutions,
                   {{0.5 * x.scene.cell_length, x.scene.dx, x.scene.cell_length}, {0.0, x.scene.dx, 0.0}},
                   1.0 / x.c.segregation_samples_per_revolution),
        seg_dt_(x.rev_time / x.c.segregation_samples_per_revolution) {
    if (x.c.mixing) sampler_.require_usable_boxes(sim, x.element(), x.c.box_m, x.scene.dx);
    run.result.mixing.rule = sampler_.rule();
    snapshots_.resume(std::move(run.snapshots));
  }

  // At run time t after a step: sets the tracers when they are due, and samples them once set.
  void after_step(const ElementRunContext& x, Simulation& sim, double t, ElementRunProgress& run, Progress& progress);
  const std::vector<diag::TracerSnapshot>& snapshots() const { return snapshots_.snapshots(); }
  // The snapshots and each kind's decay fit into the result.
  void report(ElementRunResult& r) const;

 private:
  SegregationSampler sampler_;
  diag::TracerSnapshotter snapshots_;
  double seg_dt_;
};

void MixingStage::after_step(const ElementRunContext& x, Simulation& sim, double t, ElementRunProgress& run,
                             Progress& progress) {
  MixingResult& m = run.result.mixing;
  if (x.c.mixing && !run.tracers_set && tracers_due(x, t, run.flow_converged)) {
    set_tracers(sim, x.scene, x.g);
    run.tracers_set = true;
    m.tracer_time = t;
    run.next_seg = t;
    run.t_end = t + x.c.mixing_revolutions * x.rev_time;
    // The tracers wait for a steady flow, up to twice tracer_start_revolutions, so the end moves with them.
    progress.set_total(run.t_end * x.o.speed_rps);
  }
  if (!run.tracers_set || t < run.next_seg) return;
  run.next_seg += seg_dt_;
  const auto s = sampler_.sample(sim);
  m.N.push_back((t - m.tracer_time) * x.o.speed_rps);
  for (int k = 0; k < 3; ++k) m.S[k].push_back(s[k].S);
  m.last = s;
  snapshots_.sample(sim.particles(), m.N.back(), t);
}

void MixingStage::report(ElementRunResult& r) const {
  r.mixing.snapshots = snapshots_.snapshots();
  for (int k = 0; k < 3 && r.mixing.N.size() >= 3; ++k)
    r.mixing.fits[k] = tracer_decay_fit(r.mixing.N, r.mixing.S[k], r.mixing.last[k].S_random);
}

// The time-averaged fields of the mid cross-section (ElementRunControl::section_average) from the spin-up's end.
void start_section_average(const ElementRunContext& x, double analysed_from, ElementRunProgress& run) {
  if (!x.c.section_average || run.section) return;
  const auto box = x.g.fluid_box();
  run.section.emplace(diag::grid_covering(box.lo.x(), box.lo.y(), box.hi.x(), box.hi.y(), x.scene.dx), analysed_from,
                      x.clock.window);
}

// Over V*'s window, whose start-up cut the fields share (the flow has settled by then), or, where that window
// holds no whole block, over every sample after the spin-up.
void report_section_average(const SectionSampler& sampler, double analysed_from, const ElementRunProgress& run,
                            ElementRunResult& r) {
  r.section = run.section->average(r.v.average.t_begin, r.v.average.t_end);
  r.section_over_window = r.section->samples > 0;
  if (!r.section_over_window) r.section = run.section->average(analysed_from, std::numeric_limits<double>::infinity());
  r.section_plane_time = sampler.reference_time();
  r.section_plane_z = sampler.reference_plane();
}

// The wall time of this part of a run (a resumed one's since its resume) and the solver's counters at its start, for
// the rates. The observer's output time is kept out of the rates, so they stay comparable with runs that write nothing.
class RunTimer {
 public:
  explicit RunTimer(const Simulation& sim) : pairs0_(sim.pair_interactions()), psteps0_(sim.particle_steps()) {}

  double seconds() const { return seconds_since(t0_); }

  void observe(const StepObserver& observer, const Simulation& sim) {
    if (!observer) return;
    const auto o0 = Clock::now();
    observer(sim);
    observer_seconds_ += seconds_since(o0);
  }

  // The wall time summed over the run's parts; the rates of this part, as the counters are.
  void report(const Simulation& sim, double earlier_wall_seconds, ElementRunResult& r) const {
    const double this_part = seconds();
    r.wall_seconds = earlier_wall_seconds + this_part;
    const double compute_seconds = this_part - observer_seconds_;
    r.particle_steps_per_s = (sim.particle_steps() - psteps0_) / compute_seconds;
    r.pairs_per_s = (sim.pair_interactions() - pairs0_) / compute_seconds;
  }

 private:
  Clock::time_point t0_ = Clock::now();
  double pairs0_, psteps0_;
  double observer_seconds_ = 0.0;
};

// Checkpoint handling during the run: one every interval_wall_s of wall time, with the run's wall time so far.
class CheckpointWriter {
 public:
  explicit CheckpointWriter(const ElementCheckpointing& checkpoints) : checkpoints_(checkpoints) {}

  bool due() const {
    return !checkpoints_.dir.empty() && seconds_since(last_) >= checkpoints_.interval_wall_s;
  }

  void save(const Simulation& sim, const MixingStage& mixing, double run_seconds, ElementRunProgress& run) {
    run.snapshots = mixing.snapshots();
    const double before = run.wall_seconds;
    run.wall_seconds += run_seconds;
    save_element_run(checkpoints_.dir, sim, run);
    run.wall_seconds = before;
    last_ = Clock::now();
  }

 private:
  const ElementCheckpointing& checkpoints_;
  Clock::time_point last_ = Clock::now();
};

}  // namespace

RunClock run_clock(const geometry::ElementGeometry& g, const ElementRunOptions& o, const ElementRunControl& c) {
  const double H = g.derived().channel_depth;
  const double tau = o.density * H * H / (std::numbers::pi * std::numbers::pi * o.viscosity);
  const bool steady = g.element().type == geometry::ElementType::conveying;
  // A kneading block's cell holds whole discs, disc k turned k·stagger from the first: turning both screws by one
  // stagger is the same block shifted by one disc, which the periodic cell does not see. So V* and P* repeat after
  // stagger/(2π n), a quarter of 1/(z n) for K30 and a half for K60.
  const double window =
      steady ? c.window_relaxation_times * tau : std::abs(g.element().stagger) / (2.0 * std::numbers::pi * o.speed_rps);
  return {tau, window, window / c.samples_per_window, steady};
}

diag::DecayFit tracer_decay_fit(std::span<const double> N, std::span<const double> S, double S_random) {
  diag::DecayFitOptions fo;
  fo.min_S = S_random;
  // A segment spans half a revolution at least: S wobbles with the screws' period (1/3 or 1/2 revolution), and a
  // shorter segment fits that wobble rather than a phase of mixing.
  if (N.size() >= 2 && N.back() > N.front()) {
    const double spacing = (N.back() - N.front()) / static_cast<double>(N.size() - 1);
    fo.min_points = std::max<std::size_t>(fo.min_points, static_cast<std::size_t>(std::lround(0.5 / spacing)) + 1);
  }
  return diag::fit_segregation_decay(N, S, fo);
}

ElementRunResult run_element(Simulation& sim, const ElementScene& scene, const geometry::ElementGeometry& g,
                             const ElementRunOptions& o, const ElementRunControl& c, const StepObserver& observer,
                             const ElementCheckpointing& checkpoints, const std::optional<WarmStart>& warm) {
  if (warm && c.mixing) throw std::logic_error("a mixing run is never warm-started");
  const ElementRunContext x = element_run_context(scene, g, o, c);
  require_steps_within_limit(x, sim);
  ElementRunProgress run = start_element_run(x, sim.time(), warm);
  const bool resumed = resume_element_run(x, checkpoints.dir, sim, run);
  const double analysed_from = spin_up_end(x, run.t_start);
  // The run's own clock: from its start, which a warm start takes from its source.
  const auto run_time = [&] { return sim.time() - run.t_start; };
  describe_element_run(x, run, resumed, run.result);

  Progress progress(fmt::format("element {}", x.element()),
                    c.mixing ? c.tracer_start_revolutions + c.mixing_revolutions : c.max_revolutions, "rev");
  if (resumed) progress.resumed_at(run_time() * o.speed_rps);
  if (run.tracers_set) progress.set_total(run.t_end * o.speed_rps);
  if (!c.mixing) progress.may_stop_at(run.t_min * o.speed_rps);
  MixingStage mixing(x, sim, run);
  const SectionSampler section(scene, g, run.t_start);
  start_section_average(x, analysed_from, run);

  RunTimer timer(sim);
  CheckpointWriter checkpoint(checkpoints);
  const FlowCensus census(x, sim);
  timer.observe(observer, sim);
  ElementRunResult& r = run.result;
  while (run_time() < run.t_end) {
    if (checkpoint.due()) checkpoint.save(sim, mixing, timer.seconds(), run);
    sim.step();
    timer.observe(observer, sim);
    const double t = run_time();
    if (t >= run.next_sample) {
      sample_flow(x, sim, t, run);
      if (run.section && t >= analysed_from) section.sample(sim, t, *run.section);
      census.log(x, sim, run, t);
    }
    if (check_convergence(x, t, analysed_from, run) && !c.mixing) {
      r.stop_reason = "averages converged";
      break;
    }
    mixing.after_step(x, sim, t, run, progress);
    progress.update(t * o.speed_rps);
  }
  if (r.stop_reason.empty()) {
    r.stop_reason = c.mixing ? "mixing revolutions done" : "revolution limit reached";
    progress.finish();
  } else {
    progress.finish_early(run_time() * o.speed_rps, "converged");
  }

  report_series(x, analysed_from, run);
  if (c.mixing) mixing.report(r);
  if (run.section) report_section_average(section, analysed_from, run, r);
  r.steps = sim.steps();
  r.revolutions = run_time() * o.speed_rps;
  timer.report(sim, run.wall_seconds, r);
  return std::move(r);
}

}  // namespace tsesim::sph
