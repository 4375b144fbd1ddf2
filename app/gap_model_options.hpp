#pragma once
// The gap model's command-line options (sph/solver/gap_model.hpp), declared once for every command that runs SPH.
#include <CLI/CLI.hpp>

#include "sph/solver/gap_model.hpp"

namespace tsesim::app {

void add_gap_model_options(CLI::App& sub, sph::GapModel& gap);

}  // namespace tsesim::app
