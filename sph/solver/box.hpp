#pragma once
// The simulation box: bounds and which axes are periodic. Along a non-periodic axis the bounds only need
// to enclose the fluid (walls keep it in); along a periodic axis they are the period.
#include <array>

#include <Eigen/Core>

namespace tsesim::sph {

struct Box {
  Eigen::Vector3d lo = Eigen::Vector3d::Zero();
  Eigen::Vector3d hi = Eigen::Vector3d::Ones();
  std::array<bool, 3> periodic{false, false, false};

  Eigen::Vector3d length() const { return hi - lo; }
};

}  // namespace tsesim::sph
