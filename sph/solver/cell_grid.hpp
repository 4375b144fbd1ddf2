#pragma once
// Cell-linked neighbour search. Cells are at least the kernel support (2h) wide, so every neighbour of a
// particle lies in the 27 cells around its own; particles are kept sorted by cell so that each cell is a
// contiguous range of the arrays.
#include <array>
#include <cstdint>
#include <vector>

#include "sph/solver/box.hpp"
#include "sph/solver/particles.hpp"

namespace tsesim::sph {

struct NeighbourCell {
  int cell;
  double sx, sy, sz;  // image shift added to the neighbour's position across a periodic boundary
};

class CellGrid {
 public:
  CellGrid() = default;
  // Throws InputError when a periodic axis holds fewer than 3 cells (an image would be counted twice).
  CellGrid(const Box& box, double support);

  int cells() const { return n_[0] * n_[1] * n_[2]; }
  const std::array<int, 3>& dims() const { return n_; }
  // Wraps periodic coordinates into the box, then sorts all particle arrays by cell.
  void sort(Particles& p);
  int begin(int cell) const { return start_[cell]; }
  int end(int cell) const { return start_[cell + 1]; }
  // The up to 27 cells around `cell` with their periodic shifts; returns how many were written.
  int neighbours(int cell, NeighbourCell* out) const;

 private:
  int cell_of(double x, double y, double z) const;

  Box box_;
  std::array<int, 3> n_{1, 1, 1};
  std::array<double, 3> inv_w_{1, 1, 1};
  std::vector<int> start_, count_, cell_, order_;
  std::vector<double> scratch_;
  std::vector<std::int32_t> scratch_i_;
};

}  // namespace tsesim::sph
