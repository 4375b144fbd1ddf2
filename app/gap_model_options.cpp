#include "app/gap_model_options.hpp"

#include <fmt/format.h>

#include "app/option_checks.hpp"

namespace tsesim::app {

void add_gap_model_options(CLI::App& sub, sph::GapModel& gap) {
  sub.add_flag("--gap-model,!--no-gap-model", gap.enabled,
               "Unresolved-gap model (Eitzlmayr & Khinast 2015): a particle between two facing walls closer than the "
               "threshold takes the viscous terms and wall tractions of the plane Couette-Poiseuille flow across it");
  sub.add_option("--gap-threshold-over-dx", gap.threshold_over_dx,
                 fmt::format("With --gap-model: the gap width below which it acts [dx] (default {:g}; at most 4 h/dx)",
                             sph::GapModel{}.threshold_over_dx))
      ->check(check::InRange(0.05, 8.0));
}

}  // namespace tsesim::app
