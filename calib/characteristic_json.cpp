#include "calib/characteristic_json.hpp"

#include <cmath>
#include <string>

namespace tsesim::calib {
namespace {

// A value that is not finite is written anyway (as null), so that the loader rejects it; a standard error or an
// R^2 that is not finite (too few points to know it; a constant power has no slope to explain) is left out.
void put(nlohmann::json& j, const char* name, const Estimate& e) {
  j[name] = e.value;
  if (std::isfinite(e.stderr_value)) j[std::string(name) + "_stderr"] = e.stderr_value;
}

void put_if_finite(nlohmann::json& j, const char* name, double v) {
  if (std::isfinite(v)) j[name] = v;
}

}  // namespace

nlohmann::json characteristic_json(const Characteristic& c) {
  nlohmann::json j;
  j["flow_neutral"] = c.neutral;
  j["power_constant"] = c.power_constant;
  if (c.neutral) {
    put(j, "A0", c.A0);
  } else {
    put(j, "A1", c.A1);
    put(j, "A2", c.A2);
    // Why the power is a line or a constant: |slope| / stderr against Student's quantile.
    put_if_finite(j, "power_slope_t", c.power_slope_t);
    put_if_finite(j, "power_slope_threshold", c.power_slope_threshold);
  }
  if (c.power_constant) {
    put(j, "B0", c.B0);
  } else {
    put(j, "B1", c.B1);
    put(j, "B2", c.B2);
  }
  put_if_finite(j, "r2_pressure", c.r2_pressure);
  put_if_finite(j, "r2_power", c.r2_power);
  j["points"] = c.points;
  if (c.pressure_error_dof > 0) j["pressure_error_dof"] = c.pressure_error_dof;
  if (c.power_error_dof > 0) j["power_error_dof"] = c.power_error_dof;
  return j;
}

}  // namespace tsesim::calib
