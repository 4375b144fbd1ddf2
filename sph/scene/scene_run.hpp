#pragma once
// Runs a scene into a run folder: time series CSV, optional ParaView files, checkpoints, and the work
// rates (particle-steps and pair interactions per second) in the results.
#include <atomic>

#include <nlohmann/json.hpp>

#include "common/output.hpp"
#include "sph/scene/scene.hpp"

namespace tsesim::sph {

struct RunControl {
  const std::atomic<bool>* stop = nullptr;  // set by a signal handler: checkpoint and return
  long stop_at_step = -1;                   // the same, at a given step (tests, batch queues)
  bool resume = false;                      // continue from the folder's checkpoint.bin
};

// Throws InputError when the scene's duration takes more than kMaxRunSteps steps of sim's dt; run_scene checks it
// first, and a caller checks it before it makes the run folder.
void require_feasible_run(const Scene& scene, const Simulation& sim);

struct RunOutcome {
  bool completed = false;  // false: stopped early, checkpoint written
  nlohmann::json results;
};

inline constexpr const char* kCheckpointFile = "checkpoint.bin";
inline constexpr const char* kTimeSeriesFile = "timeseries.csv";

// `sim` must have been built from scene.setup. Every MPI rank runs this; only the output rank passes a
// folder (the others pass nullptr and write nothing); all read a resumed checkpoint from `dir`. Throws
// UnstableRunError from the stability guard.
RunOutcome run_scene(const Scene& scene, Simulation& sim, RunFolder* folder, const std::filesystem::path& dir,
                     const RunControl& control);

}  // namespace tsesim::sph
