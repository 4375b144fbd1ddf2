#pragma once
// Cell-linked neighbour search. Cells are at least half the kernel support (h) wide, so every neighbour
// of a particle lies in the 5 x 5 x 5 cells around its own (27 % of that volume is inside the support,
// against 15 % for 3 x 3 x 3 cells of 2h). Particles are kept sorted by cell, x fastest, so the cells of
// one row are one contiguous range of the arrays.
#include <array>
#include <cstdint>
#include <vector>

#include "sph/solver/box.hpp"
#include "sph/solver/particles.hpp"

namespace tsesim::sph {

// Particles [begin, end) of the sorted arrays, all seen through the same periodic image shift.
struct NeighbourRange {
  int begin, end;
  double sx, sy, sz;  // image shift added to the neighbour's position across a periodic boundary
};

inline constexpr int kCellsPerSupport = 2;
inline constexpr int kMaxNeighbourRanges = (2 * kCellsPerSupport + 1) * (2 * kCellsPerSupport + 1) * 3;

class CellGrid {
 public:
  CellGrid() = default;
  // Throws InputError when a periodic axis is shorter than 2.5 supports (an image would be counted twice).
  CellGrid(const Box& box, double support);

  int cells() const { return n_[0] * n_[1] * n_[2]; }
  const std::array<int, 3>& dims() const { return n_; }
  // Wraps periodic coordinates into the box, then sorts all particle arrays by cell.
  void sort(Particles& p);
  // begin(cells()) is the particle count.
  int begin(int cell) const { return start_[cell]; }
  int end(int cell) const { return start_[cell + 1]; }
  // The particle ranges of the cells around `cell` with their periodic shifts; returns how many were
  // written (at most kMaxNeighbourRanges).
  int neighbours(int cell, NeighbourRange* out) const;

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
