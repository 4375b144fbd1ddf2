#include "sph/solver/cell_grid.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "common/errors.hpp"

namespace tsesim::sph {

CellGrid::CellGrid(const Box& box, double support) : box_(box) {
  const auto len = box.length();
  const int reach = kCellsPerSupport;
  for (int a = 0; a < 3; ++a) {
    if (!(len[a] > 0.0)) throw InputError(fmt::format("box: axis {} has no positive length", "xyz"[a]));
    n_[a] = std::max(1, static_cast<int>(std::floor(len[a] * reach / support)));
    if (box.periodic[a] && n_[a] < 2 * reach + 1)
      throw InputError(fmt::format(
          "box: periodic axis {} is {:.4g} m long; expected at least 2.5 kernel supports (2.5 x {:.4g} m)",
          "xyz"[a], len[a], support));
    inv_w_[a] = n_[a] / len[a];
  }
  start_.assign(cells() + 1, 0);
  count_.assign(cells(), 0);
}

int CellGrid::cell_of(double x, double y, double z) const {
  const double c[3] = {x, y, z};
  int idx[3];
  for (int a = 0; a < 3; ++a) {
    const int i = static_cast<int>(std::floor((c[a] - box_.lo[a]) * inv_w_[a]));
    idx[a] = std::clamp(i, 0, n_[a] - 1);
  }
  return (idx[2] * n_[1] + idx[1]) * n_[0] + idx[0];
}

void CellGrid::sort(Particles& p) {
  const std::size_t n = p.size();
  const auto len = box_.length();
  std::vector<double>* coord[3] = {&p.x, &p.y, &p.z};
  for (int a = 0; a < 3; ++a) {
    if (!box_.periodic[a]) continue;
    auto& c = *coord[a];
    const double lo = box_.lo[a], L = len[a];
    for (std::size_t i = 0; i < n; ++i) {
      if (c[i] < lo || c[i] >= lo + L) {
        c[i] -= L * std::floor((c[i] - lo) / L);
        if (c[i] >= lo + L) c[i] = lo;  // round-off at the upper edge
      }
    }
  }
  cell_.resize(n);
  order_.resize(n);
  std::fill(count_.begin(), count_.end(), 0);
  for (std::size_t i = 0; i < n; ++i) {
    cell_[i] = cell_of(p.x[i], p.y[i], p.z[i]);
    ++count_[cell_[i]];
  }
  start_[0] = 0;
  for (int c = 0; c < cells(); ++c) start_[c + 1] = start_[c] + count_[c];
  std::fill(count_.begin(), count_.end(), 0);
  for (std::size_t i = 0; i < n; ++i) order_[start_[cell_[i]] + count_[cell_[i]]++] = static_cast<int>(i);

  // The rates (ax.., drho, p) are recomputed after every sort, so only the carried state moves.
  scratch_.resize(n);
  for (auto* a : {&p.x, &p.y, &p.z, &p.vx, &p.vy, &p.vz, &p.rho, &p.vtx, &p.vty, &p.vtz, &p.rhot}) {
    for (std::size_t i = 0; i < n; ++i) scratch_[i] = (*a)[order_[i]];
    a->swap(scratch_);
  }
  scratch_i_.resize(n);
  for (std::size_t i = 0; i < n; ++i) scratch_i_[i] = p.label[order_[i]];
  p.label.swap(scratch_i_);
}

int CellGrid::neighbours(int cell, NeighbourRange* out) const {
  const int ix = cell % n_[0], iy = (cell / n_[0]) % n_[1], iz = cell / (n_[0] * n_[1]);
  const auto len = box_.length();
  const int reach = kCellsPerSupport;
  // Wraps index i on axis a; false when it falls off a non-periodic axis.
  const auto wrap = [&](int a, int& i, double& shift) {
    shift = 0.0;
    if (i >= 0 && i < n_[a]) return true;
    if (!box_.periodic[a]) return false;
    // A neighbour across the lower edge is the image of a particle near the upper edge, and back.
    shift = i < 0 ? -len[a] : len[a];
    i = i < 0 ? i + n_[a] : i - n_[a];
    return true;
  };
  int k = 0;
  for (int dz = -reach; dz <= reach; ++dz) {
    int jz = iz + dz;
    double sz;
    if (!wrap(2, jz, sz)) continue;
    for (int dy = -reach; dy <= reach; ++dy) {
      int jy = iy + dy;
      double sy;
      if (!wrap(1, jy, sy)) continue;
      const int row = (jz * n_[1] + jy) * n_[0];
      // A row that needs no wrap along x is one contiguous range: the common case, taken without a cell loop.
      if (ix - reach >= 0 && ix + reach < n_[0]) {
        out[k++] = {start_[row + ix - reach], start_[row + ix + reach + 1], 0.0, sy, sz};
        continue;
      }
      for (int dx = -reach; dx <= reach; ++dx) {
        int jx = ix + dx;
        double sx;
        if (!wrap(0, jx, sx)) continue;
        const int c = row + jx;
        // Consecutive cells of a row under the same shift merge into one range.
        if (k > 0 && out[k - 1].end == start_[c] && out[k - 1].sx == sx && out[k - 1].sy == sy &&
            out[k - 1].sz == sz && dx > -reach) {
          out[k - 1].end = start_[c + 1];
          continue;
        }
        out[k++] = {start_[c], start_[c + 1], sx, sy, sz};
      }
    }
  }
  return k;
}

}  // namespace tsesim::sph
