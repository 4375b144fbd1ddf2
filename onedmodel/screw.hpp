#pragma once
// A screw configuration resolved against its element library and cut into cells (structure of arrays).
#include <cstddef>
#include <string>
#include <vector>

#include "onedmodel/element_library.hpp"
#include "onedmodel/screw_config.hpp"

namespace tsesim::oned {

struct PlacedElement {
  ElementSpec spec;
  double z_start_m = 0.0;
  std::size_t first_cell = 0, cell_count = 0;
};

struct Screw {
  Machine machine;
  std::vector<PlacedElement> elements;  // feed to die
  // Per cell: start, length, free volume, owning element.
  std::vector<double> z_start_m, dz_m, volume_m3;
  std::vector<std::size_t> element_of;
  double length_m = 0.0;
  double free_volume_m3 = 0.0;

  std::size_t cells() const { return dz_m.size(); }
  double z_mid(std::size_t i) const { return z_start_m[i] + 0.5 * dz_m[i]; }
  const ElementSpec& spec_of_cell(std::size_t i) const { return elements[element_of[i]].spec; }
};

// Places the configuration's elements and cuts each into ceil(L / cell_length) cells (at least two). An
// element the library lacks is a ConfigError at its entry in the configuration.
Screw build_screw(const ScrewConfig& cfg, const ElementLibrary& lib);

// The same from names alone (tests, benchmarks): elements in order, no configuration file.
Screw build_screw(const std::vector<std::string>& names, const ElementLibrary& lib, double cell_length_m);

// The same elements with element e cut into ceil(L_e / cell_length_m[e]) cells (at least two).
Screw recut(const Screw& screw, const std::vector<double>& cell_length_m);

}  // namespace tsesim::oned
