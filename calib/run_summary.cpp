#include "calib/run_summary.hpp"

#include <cmath>
#include <memory>

#include <fmt/format.h>

#include "sph/scene/element_report.hpp"

namespace tsesim::calib {
namespace {

double error_or_unknown(const config::Node& n, const char* key) {
  if (!n.has(key)) n.fail(key, "missing key; expected a standard error (a number, or null when unknown)");
  const auto& v = n.raw()[key];
  if (v.is_null() || (v.is_number() && !std::isfinite(v.get<double>()))) return 0.0;
  const double e = n.number(key, config::Range::any());
  if (e < 0.0) n.fail(key, "expected a standard error >= 0");
  return e;
}

// The series' `periods` (element_run_summary's V_star_series, P_star_series), less one.
int error_dof(const config::Node& n, const char* series) {
  const auto& j = n.raw();
  if (!j.contains(series) || !j[series].is_object() || !j[series].contains("periods")) return 0;
  const auto& periods = j[series]["periods"];
  return periods.is_number_integer() && periods.get<int>() > 1 ? periods.get<int>() - 1 : 0;
}

}  // namespace

RunPoint read_run_point(const config::Node& s) {
  RunPoint p;
  p.fz = s.number("fz_m_s2");
  // A run that averaged no whole period after its start-up has no V* or P* (null in its summary).
  for (const char* key : {"V_star", "P_star"}) {
    const nlohmann::json v = s.raw().value(key, nlohmann::json(0.0));
    if (v.is_null() || (v.is_number() && !std::isfinite(v.get<double>())))
      s.fail(key, "no value: the run averaged no whole period after its start-up; give it more revolutions "
                  "(--max-rev)");
  }
  // A run whose relaxed guard let it past weak compressibility measured a compressible flow, not the element's.
  if (s.has("max_density_deviation")) {
    const double d = s.number("max_density_deviation", config::Range::non_negative());
    if (d > sph::kWeakCompressibilityLimit)
      s.fail("max_density_deviation",
             fmt::format("{:.3g} is past the {:g} of weak compressibility: the run measured a compressible flow; "
                         "raise the speed of sound (--sound-speed-m-s)",
                         d, sph::kWeakCompressibilityLimit));
  }
  p.v_star = s.number("V_star");
  p.v_star_stderr = error_or_unknown(s, "V_star_stderr");
  p.dp_star = s.number("dp_star");
  p.p_star = s.number("P_star");
  p.p_star_stderr = error_or_unknown(s, "P_star_stderr");
  p.revolutions = s.number("revolutions", config::Range::non_negative());
  p.wall_time_s = s.number("wall_time_s", config::Range::non_negative());
  p.converged = s.boolean("converged");
  p.v_star_dof = error_dof(s, "V_star_series");
  p.p_star_dof = error_dof(s, "P_star_series");
  return p;
}

RunPoint read_run_point(const nlohmann::json& summary, const std::string& origin) {
  return read_run_point(config::Node(std::make_shared<const nlohmann::json>(summary), origin));
}

}  // namespace tsesim::calib
