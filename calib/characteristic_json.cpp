#include "calib/characteristic_json.hpp"

#include <string>

namespace tsesim::calib {
namespace {

void put(nlohmann::json& j, const char* name, const Estimate& e) {
  j[name] = e.value;
  j[std::string(name) + "_stderr"] = e.stderr_value;
}

}  // namespace

nlohmann::json characteristic_json(const Characteristic& c) {
  nlohmann::json j;
  j["flow_neutral"] = c.neutral;
  if (c.neutral) {
    put(j, "A0", c.A0);
    put(j, "B0", c.B0);
  } else {
    put(j, "A1", c.A1);
    put(j, "A2", c.A2);
    put(j, "B1", c.B1);
    put(j, "B2", c.B2);
  }
  j["r2_pressure"] = c.r2_pressure;
  j["r2_power"] = c.r2_power;
  j["points"] = c.points;
  return j;
}

}  // namespace tsesim::calib
