#pragma once
// Plain descriptions of a machine and of a screw element (SI units), and their readers from the configs
// (configs/machines/<name>.json, configs/elements/<machine>/<ID>.json). The readers check every field
// alone; ElementGeometry::load adds the checks that need the whole geometry.
#include <optional>
#include <string>

#include "common/config.hpp"

namespace tsesim::geometry {

struct MachineSpec {
  std::string name;
  int flights = 0;
  double barrel_bore = 0.0;            // D [m]
  double screw_outer_diameter = 0.0;   // Do [m]
  double centerline_distance = 0.0;    // a [m]
  double screw_screw_clearance = 0.0;  // s [m]
  std::string note;
};

enum class ElementType { conveying, kneading };

struct ElementSpec {
  std::string name;
  std::string machine;  // name of the machine config
  ElementType type = ElementType::conveying;
  int hand = 1;  // +1 right-handed, −1 left-handed
  double pitch = 0.0;   // T [m], conveying
  double length = 0.0;  // [m]; discs × disc width for a kneading block
  double disc_width = 0.0;          // [m], kneading
  int discs = 0;                    // kneading
  double stagger = 0.0;             // [rad], kneading, > 0 (the hand gives the sense)
  double disc_tip_clearance = 0.0;  // disc tip to barrel [m], kneading
  std::optional<double> screw_barrel_clearance;  // overrides (D − Do)/2 [m]
  std::optional<double> screw_screw_clearance;   // overrides the machine's [m]
  std::string note;
};

MachineSpec read_machine(const config::Node& n);
ElementSpec read_element(const config::Node& n);

}  // namespace tsesim::geometry
