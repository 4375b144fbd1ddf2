#pragma once
// Work split across MPI ranks. Every rank holds and integrates all particles (replicated data), so the
// state stays identical everywhere; the rate evaluation, which is nearly all the work, is split into
// contiguous slabs of cells (z slowest in the sort order), balanced by particle count, and the rates of
// each slab are then gathered by all ranks. The particle rates are therefore bit-identical to one rank's;
// only the wall force sums are added in another order (round-off). With one rank (or MPI never started)
// this is a no-op.
#include <span>
#include <utility>
#include <vector>

#include "sph/solver/cell_grid.hpp"

namespace tsesim::sph {

class RankSplit {
 public:
  RankSplit();
  int ranks() const { return ranks_; }
  // The cells [first, last) whose rates this rank evaluates.
  std::pair<int, int> own_cells(const CellGrid& grid) const { return cells_of(grid, rank_); }
  // Gives every rank the per-particle values of `fields` that each slab evaluated (the density rates and
  // accelerations, and the shifts of a run that shifts its particles).
  void gather(const CellGrid& grid, std::span<std::vector<double>* const> fields);
  // True on every rank when `flag` is true on any (a signal may reach the ranks a step apart).
  bool any(bool flag) const;
  // Sums `n` doubles over all ranks in place.
  void sum(double* data, int n) const;

 private:
  std::pair<int, int> cells_of(const CellGrid& grid, int rank) const;
  int ranks_ = 1, rank_ = 0;
  std::vector<double> buffer_;
  std::vector<int> counts_, displs_;
};

}  // namespace tsesim::sph
