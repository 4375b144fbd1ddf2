#include "sph/solver/neighbour_list.hpp"

#include <algorithm>
#include <cmath>

namespace tsesim::sph {

NearestImage::NearestImage(const Box& box) {
  const auto len = box.length();
  for (int a = 0; a < 3; ++a) {
    if (!box.periodic[a]) continue;
    len_[a] = len[a];
    half_[a] = 0.5 * len[a];
  }
}

namespace {

// The list radius: support + skin, shortened to what the shortest periodic axis allows (2.5 radii, CellGrid).
double list_radius(const Box& box, double support, double skin) {
  double r = support + std::max(0.0, skin);
  const auto len = box.length();
  for (int a = 0; a < 3; ++a)
    if (box.periodic[a]) r = std::min(r, len[a] / 2.5 * (1.0 - 1e-12));
  return std::max(r, support);
}

}  // namespace

NeighbourList::NeighbourList(const Box& box, double support, double skin)
    : box_(box), support_(support), radius_(list_radius(box, support, skin)), grid_(box, radius_), image_(box) {}

bool NeighbourList::wrap_and_check(Particles& p, int threads) {
  const long n = static_cast<long>(p.size());
  const auto len = box_.length();
  const Box& b = box_;
  double moved2 = 0.0;
#pragma omp parallel for reduction(max : moved2) schedule(static) num_threads(threads)
  for (long i = 0; i < n; ++i) {
    double* c[3] = {&p.x[i], &p.y[i], &p.z[i]};
    for (int a = 0; a < 3; ++a) {
      if (!b.periodic[a]) continue;
      double& v = *c[a];
      if (v < b.lo[a])
        v += len[a];
      else if (v >= b.hi[a])
        v -= len[a];
    }
    if (built_) {
      double dx = p.x[i] - x0_[i], dy = p.y[i] - y0_[i], dz = p.z[i] - z0_[i];
      image_.apply(dx, dy, dz);
      moved2 = std::max(moved2, dx * dx + dy * dy + dz * dz);
    }
  }
  // Two particles that each moved half the skin toward each other have closed the whole skin.
  const double half_skin = 0.5 * (radius_ - support_);
  return !built_ || moved2 >= half_skin * half_skin;
}

int NeighbourList::list_particle(const Particles& p, int i, const NeighbourRange* nb, int nn, int* out) const {
  const double r2max = radius_ * radius_;
  const double xi = p.x[i], yi = p.y[i], zi = p.z[i];
  int count = 0;
  for (int k = 0; k < nn; ++k) {
    const double ox = xi - nb[k].sx, oy = yi - nb[k].sy, oz = zi - nb[k].sz;
    for (int j = nb[k].begin; j < nb[k].end; ++j) {
      const double dx = ox - p.x[j], dy = oy - p.y[j], dz = oz - p.z[j];
      if (j <= i || dx * dx + dy * dy + dz * dz >= r2max) continue;
      if (out) out[count] = j;
      ++count;
    }
  }
  return count;
}

void NeighbourList::rebuild(Particles& p, const RankSplit& ranks, int threads) {
  grid_.sort(p);
  const auto [c0, c1] = ranks.own_cells(grid_);
  first_ = grid_.begin(c0);
  last_ = grid_.begin(c1);
  start_.assign(static_cast<std::size_t>(last_ - first_) + 1, 0);
  // Two passes over the cells, counting and then filling, so that the list is one array written without locks.
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 1) {
      for (std::size_t k = 1; k < start_.size(); ++k) start_[k] += start_[k - 1];
      j_.resize(static_cast<std::size_t>(start_.back()));
    }
#pragma omp parallel num_threads(threads)
    {
      NeighbourRange nb[kMaxNeighbourRanges];
#pragma omp for schedule(static)
      for (int c = c0; c < c1; ++c) {
        if (grid_.begin(c) == grid_.end(c)) continue;
        const int nn = grid_.neighbours(c, nb);
        for (int i = grid_.begin(c); i < grid_.end(c); ++i) {
          if (pass == 0)
            start_[i - first_ + 1] = list_particle(p, i, nb, nn, nullptr);
          else
            list_particle(p, i, nb, nn, j_.data() + start_[i - first_]);
        }
      }
    }
  }
  x0_ = p.x;
  y0_ = p.y;
  z0_ = p.z;
  built_ = true;
  ++rebuilds_;
}

void NeighbourList::restore(Particles& p, std::vector<double> x0, std::vector<double> y0, std::vector<double> z0,
                            const RankSplit& ranks, int threads) {
  // The counting sort is stable, so sorting particles already in cell order leaves them where they are.
  p.x.swap(x0);
  p.y.swap(y0);
  p.z.swap(z0);
  const long builds = rebuilds_;
  rebuild(p, ranks, threads);
  rebuilds_ = builds;
  p.x.swap(x0);
  p.y.swap(y0);
  p.z.swap(z0);
}

}  // namespace tsesim::sph
