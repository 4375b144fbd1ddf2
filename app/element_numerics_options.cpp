#include "app/element_numerics_options.hpp"

#include "app/option_checks.hpp"

namespace tsesim::app {

void add_element_numerics_options(CLI::App& sub, double& cell_length_mm, const std::string& cell_help,
                                  sph::ElementRunControl& control) {
  sub.add_option("--cell-length-mm", cell_length_mm,
                 "Simulated axial length [mm] (0: the shortest period; " + cell_help + ")")
      ->check(check::NonNegative);
  sub.add_option("--min-tau", control.min_relaxation_times,
                 "Viscous relaxation times tau = rho H^2/(pi^2 eta) at least before stopping on convergence")
      ->check(check::NonNegative);
  sub.add_option("--spin-up-rev", control.spin_up_revolutions,
                 "Revolutions from rest before a characteristic run averages anything (counting those of a warm "
                 "start's source): the wall layers and clearances rearrange for revolutions (0: none)")
      ->check(check::NonNegative);
  sub.add_option("--window-tau", control.window_relaxation_times,
                 "Averaging window of a conveying element's steady flow, in tau (kneading: the geometric period)")
      ->check(check::Positive);
}

}  // namespace tsesim::app
