#pragma once
// A fitted characteristic as the element library writes it: A1 A2 B1 B2 (or A0 B0) with standard errors and R^2.
#include <nlohmann/json.hpp>

#include "calib/characteristic_fit.hpp"

namespace tsesim::calib {

nlohmann::json characteristic_json(const Characteristic& c);

}  // namespace tsesim::calib
