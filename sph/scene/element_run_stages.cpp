#include "sph/scene/element_run_stages.hpp"

#include <algorithm>
#include <numbers>
#include <span>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "common/errors.hpp"

namespace tsesim::sph {

namespace {

// The earliest stop: the spin-up's end, then at least min_revolutions and `relaxation_times` τ.
double earliest_stop(const ElementRunContext& x, double t_start, double relaxation_times) {
  return spin_up_end(x, t_start) +
         std::max(x.c.min_revolutions * x.rev_time, relaxation_times * x.clock.relaxation);
}

}  // namespace

ElementRunContext element_run_context(const ElementScene& scene, const geometry::ElementGeometry& g,
                                      const ElementRunOptions& o, const ElementRunControl& c) {
  return {scene,      g, o, c, diag::Scales{o.viscosity, o.speed_rps, g.machine().barrel_bore, scene.cell_length},
          run_clock(g, o, c), 1.0 / o.speed_rps};
}

double spin_up_end(const ElementRunContext& x, double t_start) {
  return x.c.mixing ? 0.0 : std::max(0.0, x.c.spin_up_revolutions * x.rev_time - t_start);
}

ElementRunProgress start_element_run(const ElementRunContext& x, double t_start, const std::optional<WarmStart>& warm) {
  const ElementRunControl& c = x.c;
  const double spin_up = spin_up_end(x, t_start);
  if (spin_up > 0.0 && spin_up + x.clock.window >= c.max_revolutions * x.rev_time)
    throw InputError(fmt::format("element {}: a spin-up of {:g} rev (--spin-up-rev) leaves no averaging window of {:.3g} "
                                 "rev before the revolution limit of {:g} (--max-rev); raise --max-rev",
                                 x.element(), c.spin_up_revolutions, x.clock.window * x.o.speed_rps,
                                 c.max_revolutions));
  ElementRunProgress run;
  run.t_start = t_start;
  run.t_min = earliest_stop(x, t_start, warm ? warm->min_relaxation_times : c.min_relaxation_times);
  run.warm_start = warm;
  run.next_sample = x.clock.sample;
  run.next_check = x.clock.window;
  run.t_end = c.max_revolutions * x.rev_time;
  return run;
}

bool resume_element_run(const ElementRunContext& x, const std::filesystem::path& dir, Simulation& sim,
                        ElementRunProgress& run) {
  if (dir.empty()) return false;
  auto saved = load_element_run(dir, sim);
  if (!saved) return false;
  run = std::move(*saved);
  if (run.t_min < 0.0)  // a progress file of an earlier version: a run from rest
    run.t_min = earliest_stop(x, run.t_start, x.c.min_relaxation_times);
  spdlog::info("element {}: resumed from {} at {:.4g} rev", x.element(), dir.string(),
               (sim.time() - run.t_start) * x.o.speed_rps);
  return true;
}

void describe_element_run(const ElementRunContext& x, const ElementRunProgress& run, bool resumed,
                          ElementRunResult& r) {
  r.resumed = resumed;
  r.warm_start = run.warm_start;
  r.start_time = run.t_start;
  r.dp_star = diag::pressure_star(diag::pressure_rise(x.scene.cell_length, x.o.density, x.o.fz), x.scales);
  r.clock = x.clock;
  r.viscous_stress_scale =
      x.o.viscosity * std::numbers::pi * x.g.machine().barrel_bore * x.o.speed_rps / x.g.derived().channel_depth;
}

std::size_t analyse_averages(ElementRunResult& r, double analysed_from, double window, const diag::Tolerance& tolerance) {
  // The series are written whole; the start-up detection and the averages see them from the spin-up's end.
  const auto first = static_cast<std::size_t>(std::lower_bound(r.t.begin(), r.t.end(), analysed_from) - r.t.begin());
  const auto tail = [&](const std::vector<double>& y) { return std::span(y).subspan(first); };
  r.v = diag::analyse_series(tail(r.t), tail(r.v_star), window, tolerance);
  diag::Tolerance pt = tolerance;
  pt.absolute = 0.0;
  r.p = diag::analyse_series(tail(r.t), tail(r.p_star), window, pt);
  return first;
}

bool check_convergence(const ElementRunContext& x, double t, double analysed_from, ElementRunProgress& run) {
  if (run.flow_converged || t < run.next_check || t < analysed_from) return false;
  run.next_check += x.clock.window;
  const ElementRunResult& r = run.result;
  analyse_averages(run.result, analysed_from, x.clock.window, x.c.tolerance);
  run.flow_converged = t >= run.t_min && r.v.converged && r.p.converged && r.v.startup.settled && r.p.startup.settled;
  return run.flow_converged;
}

bool tracers_due(const ElementRunContext& x, double t, bool flow_converged) {
  const double start = x.c.tracer_start_revolutions * x.rev_time;
  return t >= start && (flow_converged || t >= 2.0 * x.c.tracer_start_revolutions * x.rev_time);
}

void report_series(const ElementRunContext& x, double analysed_from, ElementRunProgress& run) {
  ElementRunResult& r = run.result;
  const double window = x.clock.window;
  const std::size_t first = analyse_averages(r, analysed_from, window, x.c.tolerance);
  if (r.p.average.periods > 0) {
    r.p_viscous_mean = diag::average_whole_periods(r.t, r.p_star_viscous, r.p.startup.time, window).mean;
    r.p_background_mean = diag::average_whole_periods(r.t, r.p_star_background, r.p.startup.time, window).mean;
  }
  for (std::size_t i = first + r.v.startup.index; i < run.density_deviation.size(); ++i)
    r.max_density_deviation = std::max(r.max_density_deviation, run.density_deviation[i]);
}

}  // namespace tsesim::sph
