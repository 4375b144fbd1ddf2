#pragma once
// ParaView particle files: one .vtp (XML PolyData, ASCII) per output time and a .pvd collection.
#include <string>
#include <vector>

#include "sph/solver/particles.hpp"

namespace tsesim::sph {

// The .vtp text: points, and per particle velocity [m/s], pressure [Pa], density [kg/m3], tracer label.
std::string vtp_text(const Particles& p);

// The .pvd text naming `files` at `times` [s].
std::string pvd_text(const std::vector<std::string>& files, const std::vector<double>& times);

}  // namespace tsesim::sph
