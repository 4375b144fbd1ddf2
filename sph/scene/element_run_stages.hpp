#pragma once
// The stages of an element run (run_element) that need no solver steps: its start or resume from a checkpoint, its
// spin-up, the averaging that decides when a characteristic run stops, the moment a mixing run sets its tracers, and
// the report of its series. The scene's fill and packing come before (make_element_scene); the sampling of the flow
// and of the tracers' segregation, which read the particles, is run_element's own.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

#include "sph/diagnostics/dimensionless.hpp"
#include "sph/scene/element_run.hpp"
#include "sph/scene/element_run_checkpoint.hpp"

namespace tsesim::sph {

// What every stage of one element run reads and none changes.
struct ElementRunContext {
  const ElementScene& scene;
  const geometry::ElementGeometry& g;
  const ElementRunOptions& o;
  const ElementRunControl& c;
  diag::Scales scales;
  RunClock clock;
  double rev_time;  // one revolution, 1/n [s]

  const std::string& element() const { return g.element().name; }
};

ElementRunContext element_run_context(const ElementScene& scene, const geometry::ElementGeometry& g,
                                      const ElementRunOptions& o, const ElementRunControl& c);

// Spin-up: its end in the run's own clock, what is left of spin_up_revolutions after the time t_start [s] that the
// flow the run starts from has run; none in a mixing run, which averages nothing.
double spin_up_end(const ElementRunContext& x, double t_start);

// A fresh run's progress from the simulation's time t_start: its sampling and checking clocks, its earliest stop
// (after the spin-up, at least min_revolutions and the relaxation times, a warm start's fewer) and its revolution
// limit. Throws InputError where the spin-up leaves no averaging window before that limit.
ElementRunProgress start_element_run(const ElementRunContext& x, double t_start, const std::optional<WarmStart>& warm);

// Checkpoint handling: replaces `run` by the progress saved in `dir`, and `sim` by its state, where `dir` holds a
// checkpoint of this run; returns whether it did.
bool resume_element_run(const ElementRunContext& x, const std::filesystem::path& dir, Simulation& sim,
                        ElementRunProgress& run);

// The run's constants in its result: where it started, its clock and its scales.
void describe_element_run(const ElementRunContext& x, const ElementRunProgress& run, bool resumed,
                          ElementRunResult& r);

// Averaging: the start-up detection, the window averages and their convergence of V* and P*, over the samples from
// the spin-up's end (`analysed_from`, the run's clock) on. P* takes no absolute tolerance (the one of V* near 0).
// Returns the index of the first sample analysed.
std::size_t analyse_averages(ElementRunResult& r, double analysed_from, double window, const diag::Tolerance& tolerance);

// Convergence control at run time t, once a window: true when V* and P* have settled and their averages have
// converged, not before run.t_min. The checks wait for the spin-up's end, then catch up with their schedule at one a
// call. Sets run.flow_converged.
bool check_convergence(const ElementRunContext& x, double t, double analysed_from, ElementRunProgress& run);

// Mixing: the tracers are set at tracer_start_revolutions once the flow has converged, at twice that whether or not.
bool tracers_due(const ElementRunContext& x, double t, bool flow_converged);

// Report of the series once the run has stopped: the final averages, P*'s parts over P*'s window, and the largest
// density deviation after V*'s start-up.
void report_series(const ElementRunContext& x, double analysed_from, ElementRunProgress& run);

}  // namespace tsesim::sph
