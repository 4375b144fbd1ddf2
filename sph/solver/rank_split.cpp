#include "sph/solver/rank_split.hpp"

#include <mpi.h>

#include <algorithm>

#include "common/parallel.hpp"

namespace tsesim::sph {

// The ranks of the solver communicator: all of them, or one alone when a campaign runs one simulation per rank.
RankSplit::RankSplit() : ranks_(solver_size()), rank_(solver_rank()) {}

std::pair<int, int> RankSplit::cells_of(const CellGrid& grid, int rank) const {
  if (ranks_ == 1) return {0, grid.cells()};
  const long n = grid.begin(grid.cells());
  // The first cell whose particles start at or beyond rank r's share of the particles.
  const auto boundary = [&](int r) {
    if (r >= ranks_) return grid.cells();
    const long target = n * r / ranks_;
    int lo = 0, hi = grid.cells();
    while (lo < hi) {
      const int mid = (lo + hi) / 2;
      if (grid.begin(mid) < target) lo = mid + 1; else hi = mid;
    }
    return lo;
  };
  return {boundary(rank), boundary(rank + 1)};
}

bool RankSplit::any(bool flag) const {
  if (ranks_ == 1) return flag;
  int v = flag ? 1 : 0;
  MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_INT, MPI_MAX, solver_communicator());
  return v != 0;
}

void RankSplit::sum(double* data, int n) const {
  if (ranks_ == 1) return;
  MPI_Allreduce(MPI_IN_PLACE, data, n, MPI_DOUBLE, MPI_SUM, solver_communicator());
}

}  // namespace tsesim::sph
