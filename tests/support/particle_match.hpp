#pragma once
// Compares two runs of the same particles whose arrays are ordered differently (each run sorts them by cell at its
// own neighbour-list builds): particles are matched through their labels, which must be 0 .. n-1.
#include <algorithm>
#include <cmath>
#include <vector>

#include "sph/solver/particles.hpp"

namespace tsesim::test {

inline void label_by_index(sph::Particles& p) {
  p.label.resize(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) p.label[i] = static_cast<std::int32_t>(i);
}

// The largest difference of a coordinate between the same particle in a and b [m].
inline double largest_position_difference(const sph::Particles& a, const sph::Particles& b) {
  std::vector<std::size_t> at_b(b.size());
  for (std::size_t i = 0; i < b.size(); ++i) at_b[static_cast<std::size_t>(b.label[i])] = i;
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::size_t j = at_b[static_cast<std::size_t>(a.label[i])];
    worst = std::max({worst, std::abs(a.x[i] - b.x[j]), std::abs(a.y[i] - b.y[j]), std::abs(a.z[i] - b.z[j])});
  }
  return worst;
}

}  // namespace tsesim::test
