#pragma once
// Work split across MPI ranks. Every rank holds and integrates all particles (replicated data), so the
// state stays identical everywhere; the rate evaluation, which is nearly all the work, is split into
// contiguous slabs of cells (z slowest in the sort order), balanced by particle count. A rank evaluates the
// pairs its slab's particles list, which give terms to particles of other slabs too, so every rank's sums
// are added up on all ranks (sum()): the same terms as one rank's, added in another order (round-off).
// With one rank (or MPI never started) this is a no-op.
#include <utility>

#include "sph/solver/cell_grid.hpp"

namespace tsesim::sph {

class RankSplit {
 public:
  RankSplit();
  int ranks() const { return ranks_; }
  // The cells [first, last) whose rates this rank evaluates.
  std::pair<int, int> own_cells(const CellGrid& grid) const { return cells_of(grid, rank_); }
  // True on every rank when `flag` is true on any (a signal may reach the ranks a step apart).
  bool any(bool flag) const;
  // Sums `n` doubles over all ranks in place.
  void sum(double* data, int n) const;

 private:
  std::pair<int, int> cells_of(const CellGrid& grid, int rank) const;
  int ranks_ = 1, rank_ = 0;
};

}  // namespace tsesim::sph
