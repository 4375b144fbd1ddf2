#include "sph/scene/scene_run.hpp"

#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "common/errors.hpp"
#include "common/progress.hpp"
#include "common/vtk_polydata.hpp"
#include "sph/scene/particle_output.hpp"
#include "sph/scene/scene_checks.hpp"

namespace tsesim::sph {

namespace {

long every(double interval, double dt) { return std::max(1L, std::lround(interval / dt)); }

std::string header(const Setup& s) {
  std::string h = "t_s,step,mean_vx_m_s,mean_vy_m_s,mean_vz_m_s,max_density_deviation,kinetic_energy_J";
  for (const auto& w : s.walls)
    h += fmt::format(",{0}_Fx_N,{0}_Fy_N,{0}_Fz_N,{0}_torque_Nm", w->name());
  return h + "\n";
}

std::string row(const Simulation& sim) {
  const Vec3 v = sim.mean_velocity();
  std::string r = fmt::format("{:.17g},{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}", sim.time(), sim.steps(), v.x(),
                              v.y(), v.z(), sim.max_density_deviation(), sim.kinetic_energy());
  for (std::size_t w = 0; w < sim.setup().walls.size(); ++w) {
    const Vec3& f = sim.wall_force(w);
    r += fmt::format(",{:.17g},{:.17g},{:.17g},{:.17g}", f.x(), f.y(), f.z(), sim.wall_torque(w));
  }
  return r + "\n";
}

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw InputError(fmt::format("--resume: cannot read {}", p.string()));
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The guard looks at the particles every few steps; the outputs (the wall forces among them) are checked as they are
// written, so that no series or summary holds NaN or Inf.
void require_finite_outputs(const Simulation& sim) {
  std::string bad;
  if (!sim.mean_velocity().allFinite()) bad = "the mean velocity";
  else if (!std::isfinite(sim.max_density_deviation())) bad = "the density deviation";
  else if (!std::isfinite(sim.kinetic_energy())) bad = "the kinetic energy";
  for (std::size_t w = 0; bad.empty() && w < sim.setup().walls.size(); ++w)
    if (!sim.wall_force(w).allFinite() || !std::isfinite(sim.wall_torque(w)))
      bad = "the force on wall " + sim.setup().walls[w]->name();
  if (!bad.empty())
    throw UnstableRunError(fmt::format("{} is not finite (NaN/Inf) at t = {:.6g} s (step {}, dt = {:.4g} s); the run "
                                       "left its stable limits between two guard checks",
                                       bad, sim.time(), sim.steps(), sim.dt()));
}

// Every how many steps the run writes its series, its particle frames and its checkpoints (0: none), and its steps.
struct StepSchedule {
  long total, series, frames, checkpoints;
};

StepSchedule step_schedule(const Scene& scene, double dt) {
  // At least one step: a duration shorter than dt still runs, so that a completed run has moved.
  return {std::max(1L, static_cast<long>(std::ceil(scene.duration / dt - 1e-9))), every(scene.output.interval, dt),
          every(scene.output.vtk_interval, dt),
          scene.output.checkpoint_interval > 0 ? every(scene.output.checkpoint_interval, dt) : 0};
}

// The series so far: a resumed run's from its folder, the solver set to its checkpoint; a fresh run's first row.
std::string start_series(const Scene& scene, Simulation& sim, const std::filesystem::path& dir, bool resume,
                         long total) {
  if (!resume) {
    require_finite_outputs(sim);
    return header(scene.setup) + row(sim);
  }
  sim.load_checkpoint(dir / kCheckpointFile);
  std::string series = read_text(dir / kTimeSeriesFile);
  spdlog::info("resumed at t = {:.6g} s (step {} of {})", sim.time(), sim.steps(), total);
  return series;
}

// What the run writes into its folder (nothing without one): particle frames and checkpoints as it goes, the series
// and the frames' collection at its end.
class SceneWriter {
 public:
  SceneWriter(RunFolder* folder, long frame_every) : folder_(folder), frame_every_(frame_every) {}

  void frame(const Simulation& sim) const {
    if (!folder_) return;
    const std::string name = particles_frame_name(static_cast<std::size_t>(sim.steps() / frame_every_));
    folder_->write_text(name, particle_vtp(sim.particles(), sim.time()));
  }

  void checkpoint(const Simulation& sim, const std::string& series) const {
    if (!folder_) return;
    sim.save_checkpoint(folder_->path(kCheckpointFile));
    folder_->write_text(kTimeSeriesFile, series);
  }

  void finish(const Simulation& sim, const std::string& series, bool frames) const {
    if (!folder_) return;
    folder_->write_text(kTimeSeriesFile, series);
    if (!frames) return;
    std::vector<vtk::CollectionEntry> entries;
    for (long s = 0; s <= sim.steps(); s += frame_every_) {
      const auto frame = static_cast<std::size_t>(s / frame_every_);
      entries.push_back({static_cast<double>(s) * sim.dt(), 0, "particles", particles_frame_name(frame)});
    }
    folder_->write_text("particles.pvd", vtk::pvd_text(entries));
  }

 private:
  RunFolder* folder_;
  long frame_every_;
};

// The wall time and rates of the steps of this process (a resumed run's since its resume).
struct RunRates {
  double seconds, particle_steps_per_s, pairs_per_s;
};

// `n`: the particles at the run's start.
RunRates rates_since(const Simulation& sim, std::chrono::steady_clock::time_point t0, long steps0, double pairs0,
                     std::size_t n) {
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double steps_done = static_cast<double>(sim.steps() - steps0);
  const double psteps = seconds > 0 ? steps_done * static_cast<double>(n) / seconds : 0.0;
  const double pairs = seconds > 0 ? (sim.pair_interactions() - pairs0) / seconds : 0.0;
  spdlog::info("{:.3e} particle-steps/s, {:.3e} pair interactions/s", psteps, pairs);
  return {seconds, psteps, pairs};
}

nlohmann::json scene_results(const Scene& scene, const Simulation& sim, std::size_t n, bool completed,
                             const RunRates& rates) {
  const Vec3 v = sim.mean_velocity();
  nlohmann::json results = {{"completed", completed},
                            {"particles", n},
                            {"steps", sim.steps()},
                            {"t_end_s", sim.time()},
                            {"dt_s", sim.dt()},
                            {"mean_velocity_m_s", {v.x(), v.y(), v.z()}},
                            {"max_density_deviation", sim.max_density_deviation()},
                            {"wall_seconds", rates.seconds},
                            {"mpi_ranks", sim.ranks()},
                            {"particle_steps_per_s", rates.particle_steps_per_s},
                            {"pair_interactions_per_s", rates.pairs_per_s}};
  nlohmann::json walls = nlohmann::json::array();
  for (std::size_t w = 0; w < scene.setup.walls.size(); ++w) {
    const Vec3& f = sim.wall_force(w);
    walls.push_back({{"name", scene.setup.walls[w]->name()}, {"force_N", {f.x(), f.y(), f.z()}}, {"torque_Nm", sim.wall_torque(w)}});
  }
  results["walls"] = walls;
  return results;
}

}  // namespace

void require_feasible_run(const Scene& scene, const Simulation& sim) {
  sim.require_steps_within_limit(scene.duration, scene.file + ": /duration_s");
}

RunOutcome run_scene(const Scene& scene, Simulation& sim, RunFolder* folder, const std::filesystem::path& dir,
                     const RunControl& control) {
  require_feasible_run(scene, sim);
  const StepSchedule k = step_schedule(scene, sim.dt());
  std::string series = start_series(scene, sim, dir, control.resume, k.total);
  const double pairs0 = sim.pair_interactions();
  const long steps0 = sim.steps();
  const std::size_t n = sim.particles().size();
  const SceneWriter writer(folder, k.frames);
  if (scene.output.vtk && !control.resume) writer.frame(sim);

  spdlog::info("{} particles, dt = {:.4g} s, {} steps to t = {:.6g} s", n, sim.dt(), k.total, scene.duration);
  Progress progress("sph", static_cast<double>(k.total), "steps");
  const auto t0 = std::chrono::steady_clock::now();
  RunOutcome outcome;
  outcome.completed = true;
  // Mean velocity at the outputs of the run's last kSteadyTail, and the last one before it, for the steadiness check.
  std::vector<Vec3> tail{sim.mean_velocity()};
  const double tail_from = (1.0 - kSteadyTail) * scene.duration;
  while (sim.steps() < k.total) {
    if (sim.any_rank(control.stop && control.stop->load()) || sim.steps() == control.stop_at_step) {
      writer.checkpoint(sim, series);
      outcome.completed = false;
      break;
    }
    sim.step();
    const long s = sim.steps();
    if (s % k.series == 0 || s == k.total) {
      require_finite_outputs(sim);
      series += row(sim);
      if (sim.time() <= tail_from) tail.clear();
      tail.push_back(sim.mean_velocity());
    }
    if (scene.output.vtk && s % k.frames == 0) writer.frame(sim);
    if (k.checkpoints > 0 && s % k.checkpoints == 0 && s < k.total) writer.checkpoint(sim, series);
    progress.update(static_cast<double>(s));
  }
  progress.finish();
  const RunRates rates = rates_since(sim, t0, steps0, pairs0, n);
  writer.finish(sim, series, scene.output.vtk);
  outcome.results = scene_results(scene, sim, n, outcome.completed, rates);
  const auto warnings = outcome.completed ? scene_warnings(sim, tail) : std::vector<std::string>{};
  for (const auto& w : warnings) spdlog::warn("{}", w);
  outcome.results["warnings"] = warnings;
  return outcome;
}

}  // namespace tsesim::sph
