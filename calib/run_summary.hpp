#pragma once
// The numbers a campaign takes from one element run's summary (sph/scene/element_report: element_run_summary).
#include <string>

#include <nlohmann/json.hpp>

#include "common/config.hpp"

namespace tsesim::calib {

struct RunPoint {
  double fz = 0.0;             // [m/s2]
  double v_star = 0.0, v_star_stderr = 0.0;
  double dp_star = 0.0;
  double p_star = 0.0, p_star_stderr = 0.0;
  double revolutions = 0.0, wall_time_s = 0.0;
  bool converged = false;
  int v_star_dof = 0, p_star_dof = 0;  // period means behind the errors, less one; 0 when the summary does not say
};

// Throws ConfigError naming the pointer when a field is missing or not a finite number. A standard error that is
// not finite (fewer than two averaging windows; JSON writes it as null) reads as 0: unknown.
RunPoint read_run_point(const config::Node& summary);
// The same for a summary held in memory; `origin` stands for the file in messages.
RunPoint read_run_point(const nlohmann::json& summary, const std::string& origin);

}  // namespace tsesim::calib
