// The rate evaluation: continuity (Eq. 3.9), momentum with artificial pressure and Morris viscosity
// (Eq. 3.11), Tait EoS (Eqs. 3.12-3.13) and the wall terms. Each pair is evaluated once, from the particle that comes
// first in the sort order (neighbour_list.hpp), and gives both particles their terms: the pair terms are symmetric
// or antisymmetric in i and j but for their own densities and pressures, which both are at hand. A thread adds the
// terms into its own block of pair sums, so threads never write to the same memory; the blocks (and the ranks'
// partial sums) are added up after the loop. The pair terms themselves are evaluated SIMD over each particle's
// neighbours (pair_terms.hpp) and added here in list order.
#include <omp.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

#include "sph/solver/pair_terms.hpp"
#include "sph/solver/simulation.hpp"

namespace tsesim::sph {

namespace {

// Calls fn with std::true_type or std::false_type, so that a run option picks a compiled variant once.
template <class Fn>
void with_flag(bool on, Fn&& fn) {
  if (on)
    fn(std::true_type{});
  else
    fn(std::false_type{});
}

// The solid of one wall within the kernel's reach of a particle: its pieces and each piece's nearest point.
struct WallHit {
  std::size_t wall;
  int count, near;
  geometry::WallPiece piece[geometry::kMaxWallPieces];
  geometry::WallPiece::Nearest nearest[geometry::kMaxWallPieces];
};

// Of the walls in reach, the two that face each other across the narrowest gap the model takes (gap_model.hpp), as
// indices into `hits`, with the particle's record; false when no two do.
bool find_gap(const WallHit* hits, std::size_t nhit, const Numerics& nm, double nu, const Vec3& x,
              const std::array<Vec3, kMaxWalls>& axis_point, std::size_t& gap1, std::size_t& gap2, GapRecord& rec) {
  double narrowest = std::numeric_limits<double>::infinity();
  for (std::size_t a = 0; a < nhit; ++a)
    for (std::size_t b = a + 1; b < nhit; ++b) {
      const WallHit &ha = hits[a], &hb = hits[b];
      const auto &na = ha.nearest[ha.near], &nb = hb.nearest[hb.near];
      const GapContact c{na.distance, nb.distance, na.normal, nb.normal, ha.piece[ha.near].velocity,
                         hb.piece[hb.near].velocity};
      if (!is_lubrication_gap(c, nm.gap, nm.dx) || c.d1 + c.d2 >= narrowest) continue;
      narrowest = c.d1 + c.d2;
      gap1 = a;
      gap2 = b;
      rec.wall1 = ha.wall;
      rec.wall2 = hb.wall;
      rec.contact = c;
    }
  if (narrowest == std::numeric_limits<double>::infinity()) return false;
  const GapContact& c = rec.contact;
  rec.drag = lubrication_drag(c, nu, nm.dx);
  rec.arm1 = x - c.d1 * c.n1 - axis_point[rec.wall1];
  rec.arm2 = x - c.d2 * c.n2 - axis_point[rec.wall2];
  return true;
}

// Particle i's sums over its pairs and walls, before they go into its row of the pair sums.
struct ParticleSums {
  double drho = 0, diff = 0, ax = 0, ay = 0, az = 0, sx = 0, sy = 0, sz = 0, vx = 0, vy = 0, vz = 0;
};

// The Tait pressures (Eqs. 3.12-3.13 of Bauer 2016) and the per-particle factors, so that the pair loop does no
// division: p/rho^2 and 1/rho.
void tait_pressures(Particles& p, const Fluid& fl, double* pr, double* inv_rho, int threads) {
  const long n = static_cast<long>(p.size());
  const double B = fl.sound_speed * fl.sound_speed * fl.density / fl.gamma;
  const double inv_rho0 = 1.0 / fl.density;
#pragma omp parallel for schedule(static) num_threads(threads)
  for (long i = 0; i < n; ++i) {
    const double r = p.rhot[i] * inv_rho0;
    p.p[i] = B * (std::pow(r, fl.gamma) - 1.0) + fl.background_pressure;
    inv_rho[i] = 1.0 / p.rhot[i];
    pr[i] = p.p[i] * inv_rho[i] * inv_rho[i];
  }
}

// Brookshaw's Laplacian 2 sum V_j (rho_i - rho_j) F_ij (F = W'/r) times delta h c; at a wall the missing neighbours
// make it a zero-flux boundary, which a fully filled domain with rigid walls is.
double density_diffusion_scale(const Fluid& fl, const Numerics& nm, double h, double m) {
  return 2.0 * nm.density_diffusion_delta * h * fl.sound_speed * m;
}

template <class K>
PairConstants pair_constants(const Fluid& fl, const Numerics& nm, double h, double m, const NearestImage& image) {
  return PairConstants{m,
                       1.0 / h,
                       4.0 * h * h,
                       K::sigma / (h * h * h * h * h),
                       m * 2.0 * fl.viscosity,
                       1.0 / K::w(1.0 / nm.h_over_dx),
                       density_diffusion_scale(fl, nm, h, m),
                       nm.ap_eps_negative,
                       nm.ap_eps_positive,
                       nm.ap_exponent,
                       image};
}

PairParticle pair_particle(const PairInputs& in, int i, double eps_neg) {
  const double pri = in.pr[i];
  return PairParticle{in.x[i],   in.y[i], in.z[i],       in.vx[i], in.vy[i], in.vz[i], in.rho[i],
                      in.p[i],   in.inv_rho[i], pri, eps_neg * std::max(-pri, 0.0)};
}

// The pair terms of particle i with its listed neighbours: i's into `s`, each neighbour's into its row of `sums`,
// in list order. Returns how many neighbours are within the support.
template <class K, bool Diffuse, bool Shift, bool Gap>
long add_pair_terms(const NeighbourList& list, int i, PressureForm form, bool tensile_control, const PairConstants& pc,
                    const PairParticle& a, const PairInputs& inputs, double* sums, PairTerms& terms,
                    ParticleSums& s) {
  constexpr std::size_t width = pair_sum_width(Shift, Gap), vslot = viscous_slot(Shift);
  long count = 0;
  const int* const js = list.begin(i);
  const std::ptrdiff_t listed = list.end(i) - js;
  for (std::ptrdiff_t b = 0; b < listed; b += kPairBatch) {
    const int* const jp = js + b;
    const int nb = static_cast<int>(std::min<std::ptrdiff_t>(kPairBatch, listed - b));
    count += pair_terms<K, Diffuse, Shift, Gap>(form, pc, a, inputs, jp, nb, terms);
    // Without tension control j takes i's pressure form.
    const double(&a_j)[3][kPairBatch] = tensile_control ? terms.a_j : terms.a_i;
    for (int k = 0; k < nb; ++k) {
      double* const sj = sums + static_cast<std::size_t>(jp[k]) * width;
      s.drho += terms.dr[k];
      sj[0] += terms.dr[k];
      if constexpr (Diffuse) {
        s.diff += terms.diff_i[k];
        sj[0] += terms.diff_j[k];
      }
      s.ax += terms.a_i[0][k];
      s.ay += terms.a_i[1][k];
      s.az += terms.a_i[2][k];
      sj[1] -= a_j[0][k];
      sj[2] -= a_j[1][k];
      sj[3] -= a_j[2][k];
      if constexpr (Gap) {
        // The viscous share apart, for the gap model to take out of a particle in a gap.
        s.vx += terms.visc[0][k];
        s.vy += terms.visc[1][k];
        s.vz += terms.visc[2][k];
        sj[vslot] -= terms.visc[0][k];
        sj[vslot + 1] -= terms.visc[1][k];
        sj[vslot + 2] -= terms.visc[2][k];
      }
      if constexpr (Shift) {
        s.sx += terms.s_i[0][k];
        s.sy += terms.s_i[1][k];
        s.sz += terms.s_i[2][k];
        sj[4] -= terms.s_j[0][k];
        sj[5] -= terms.s_j[1][k];
        sj[6] -= terms.s_j[2][k];
      }
    }
  }
  return count;
}

// Particle i's sums into its row of the pair sums, the density diffusion scaled.
template <bool Diffuse, bool Shift, bool Gap>
void store_particle_sums(const ParticleSums& s, double diff_scale, double* si) {
  constexpr std::size_t vslot = viscous_slot(Shift);
  double drho = s.drho;
  if constexpr (Diffuse) drho += diff_scale * s.diff;
  si[0] += drho;
  si[1] += s.ax;
  si[2] += s.ay;
  si[3] += s.az;
  if constexpr (Shift) {
    si[4] += s.sx;
    si[5] += s.sy;
    si[6] += s.sz;
  }
  if constexpr (Gap) {
    si[vslot] += s.vx;
    si[vslot + 1] += s.vy;
    si[vslot + 2] += s.vz;
  }
}

}  // namespace

struct WallContext {
  const geometry::WallSet& walls;
  const WallTable& table;
  const EdgeTable& edges;
  double t, reach, r0, rep_scale, eta2, m, p_bg;
  std::array<Vec3, kMaxWalls> spin, axis_point, axis_dir;
  std::array<double, kMaxWalls> far;  // beyond this clearance a wall is out of reach until the next list build
  bool keep_clearances, skip_far;
};

namespace {

// The particle's values the wall terms read; `difference` is the tension control's difference form.
struct WallParticle {
  Vec3 x, v;
  double rho, p;
  bool difference;
};

// The walls within the kernel's reach of a particle at x, into `hits`; returns how many. One query per wall not known
// to be out of reach, which describes the solid in reach as disjoint pieces (a plane, or two perpendicular planes next
// to an edge); a particle near two walls gets both. With kept clearances, a query that finds a wall out of reach
// records how far beyond it the particle is.
std::size_t walls_in_reach(const WallContext& c, const Vec3& x, double* clearance, WallHit* hits, double& queries,
                           long& inside) {
  std::size_t nhit = 0;
  for (std::size_t w = 0; w < c.walls.size(); ++w) {
    if (c.skip_far && clearance[w] > c.far[w]) continue;
    queries += 1.0;
    WallHit& hit = hits[nhit];
    hit.wall = w;
    hit.count = c.walls[w]->pieces(x, c.t, c.reach, hit.piece);
    if (c.keep_clearances && !c.skip_far)
      clearance[w] = hit.count == 0 ? c.walls[w]->sample(x, c.t).distance - c.reach : 0.0;
    if (hit.count == 0) continue;
    // The repulsion and the count of particles inside the solid go by the nearest piece only, so that a root split
    // into two pieces at a disc joint does not push twice.
    hit.near = 0;
    hit.nearest[0] = hit.piece[0].nearest();
    for (int k = 1; k < hit.count; ++k) {
      hit.nearest[k] = hit.piece[k].nearest();
      if (hit.nearest[k].distance < hit.nearest[hit.near].distance) hit.near = k;
    }
    if (hit.nearest[hit.near].distance < 0.0) ++inside;
    ++nhit;
  }
  return nhit;
}

// The half-space integrals of one piece of solid: its pressure push G and its viscous factor gv.
void half_space_terms(const WallContext& c, const geometry::WallPiece& q, Vec3& G, double& gv) {
  if (q.is_plane()) {
    G = c.table.pressure(q.a) * q.normal_a;
    gv = c.table.viscous(q.a);
  } else {
    const EdgeTerms e = c.edges.at(q.a, q.b);
    G = e.ga * q.normal_a + e.gb * q.normal_b;
    gv = e.gv;
  }
}

// The terms of one wall's solid in reach on the particle, into `s`, and their reaction on the wall, into its sums
// `acc` (force, torque, its viscous and background parts). Across a gap the gap model takes the viscous terms.
template <bool Shift>
void add_wall_terms(const WallContext& c, const WallHit& hit, bool across_gap, const WallParticle& a,
                    ParticleSums& s, double* acc) {
  const std::size_t w = hit.wall;
  const double near_d = hit.nearest[hit.near].distance;
  const Vec3 near_n = hit.nearest[hit.near].normal;
  for (int k = 0; k < hit.count; ++k) {
    const geometry::WallPiece& q = hit.piece[k];
    Vec3 G;
    double gv;
    half_space_terms(c, q, G, gv);
    const Vec3 dv = a.v - q.velocity;
    s.drho -= a.rho * G.dot(dv);
    if constexpr (Shift) {
      // G is the pressure push of the solid's missing neighbours: their share of the sum, with its sign.
      s.sx -= G.x();
      s.sy -= G.y();
      s.sz -= G.z();
    }
    // The wall's share of the sum-form pressure push and its repulsion; the fluid takes no pressure push under
    // tension control, the traction below takes both whichever form moves the fluid.
    Vec3 push = (2.0 * a.p / a.rho) * G;
    Vec3 felt = a.difference ? Vec3::Zero() : push;
    if (k == hit.near && near_d < c.r0) {
      // Bounded: a particle already inside the solid gets the full push, not an explosive one, and the stability
      // guard reports it.
      const double r = std::min(1.0, (c.r0 - near_d) / c.r0);
      const Vec3 repulsion = c.rep_scale * r * r * near_n;
      push += repulsion;
      felt += repulsion;
    }
    const double cvis = across_gap ? 0.0 : c.eta2 / a.rho * gv;
    const Vec3 acc_fluid = felt - cvis * dv;
    s.ax += acc_fluid.x();
    s.ay += acc_fluid.y();
    s.az += acc_fluid.z();
    // The Morris term is the Laplacian form of viscosity: its stress eta grad v moves the fluid right (the two forms
    // differ by a divergence-free part) but its traction on a turning curved wall is not the physical one (a
    // Taylor-Couette torque (1 + R1^2/R2^2)/2 of the exact). The wall therefore takes the traction of the symmetric
    // stress, which is the same sum with the ghost fluid moving rigidly with the wall (its rotation carried over the
    // distance d). For a fixed or sliding wall the two are the same and this is Newton's third law.
    //
    // The pressure traction is the reaction of the pressure push of the sum form, p_bg included (under tension
    // control the fluid is not pushed, but leaving the tension out of the traction made the power of a pressure flow
    // break the reciprocity of Stokes flow, B2/B1 = A2, by a factor of 4 to 11). The quadrature of a uniform p_bg
    // over the particles next to a turning screw is not zero (its exact value is), but the fluid feels it: leaving it
    // out of the wall's traction gave a P* that drifted for the whole run as the layers at the flanks rearranged,
    // while the full traction stayed steady. Its share is reported apart.
    const auto& nq = hit.nearest[k];
    const Vec3 dv_rigid = dv - nq.distance * c.spin[w].cross(nq.normal);
    const Vec3 f_bg = (-2.0 * c.m * c.p_bg / a.rho) * G, f_visc = (c.m * cvis) * dv_rigid;
    const Vec3 f = -c.m * push + f_visc;
    const Vec3 lever = a.x - nq.distance * nq.normal - c.axis_point[w];
    acc[0] += f.x();
    acc[1] += f.y();
    acc[2] += f.z();
    acc[3] += lever.cross(f).dot(c.axis_dir[w]);
    acc[4] += lever.cross(f_visc).dot(c.axis_dir[w]);
    acc[5] += lever.cross(f_bg).dot(c.axis_dir[w]);
  }
}

}  // namespace

void Simulation::evaluate_rates() {
  const bool diffuse = s_.numerics.density_diffusion_delta > 0.0, shift = !shift_x_.empty();
  with_kernel(s_.numerics.kernel, [&](auto k) {
    with_flag(diffuse, [&](auto d) {
      with_flag(shift, [&](auto sh) {
        with_flag(gap_enabled_, [&](auto g) {
          evaluate_rates_with<decltype(k), decltype(d)::value, decltype(sh)::value, decltype(g)::value>();
        });
      });
    });
  });
}

template <class K, bool Diffuse, bool Shift, bool Gap>
void Simulation::evaluate_rates_with() {
  auto& p = p_;
  const Fluid& fl = s_.fluid;
  const Numerics& nm = s_.numerics;
  tait_pressures(p, fl, pr_.data(), inv_rho_.data(), threads_);
  const PairConstants pc = pair_constants<K>(fl, nm, h_, mass_, list_.image());
  const PairInputs inputs{p.x.data(), p.y.data(),    p.z.data(), p.vtx.data(),   p.vty.data(),
                          p.vtz.data(), p.rhot.data(), p.p.data(), inv_rho_.data(), pr_.data()};
  const bool tensile_control = nm.tensile_instability_control;
  const WallContext wc = wall_context();
  const std::size_t nwall = s_.walls.size();
  std::fill(wall_scratch_.begin(), wall_scratch_.end(), 0.0);
  constexpr std::size_t width = pair_sum_width(Shift, Gap);
  double pairs = 0.0, queries = 0.0;
  long inside = 0;
  if constexpr (Gap)
    for (auto& r : gap_records_) r.clear();  // all of them: a team may come with fewer threads than asked for

#pragma omp parallel reduction(+ : pairs, queries, inside) num_threads(threads_)
  {
    double* wacc = wall_scratch_.data() + static_cast<std::size_t>(omp_get_thread_num()) * nwall * kWallSums;
    double* const sums = pair_sums_.data() + static_cast<std::size_t>(omp_get_thread_num()) * p.size() * width;
    std::vector<GapRecord>* const gaps = Gap ? &gap_records_[static_cast<std::size_t>(omp_get_thread_num())] : nullptr;
    PairTerms terms;
#pragma omp for schedule(static)
    for (int i = list_.first(); i < list_.last(); ++i) {
      const PairParticle a = pair_particle(inputs, i, pc.eps_neg);
      // Tensile instability control (Sun et al. 2017): under tension the pressure gradient takes the difference
      // form, which cannot pull particles together; its ghost across a wall has the particle's own pressure, so
      // the wall pushes nothing (the repulsion still keeps the particle out). The wall still carries the
      // particle's pressure: its traction is -p n whichever form moves the fluid.
      const bool difference = tensile_control && a.p < 0.0;
      const PressureForm form = !tensile_control ? PressureForm::sum
                                : difference     ? PressureForm::tension_difference
                                                 : PressureForm::tension_sum;
      ParticleSums s;
      const long count = add_pair_terms<K, Diffuse, Shift, Gap>(list_, i, form, tensile_control, pc, a, inputs, sums,
                                                                terms, s);
      pairs += 2.0 * static_cast<double>(count);  // the interactions the particles feel: each pair acts on both

      const WallParticle wp{Vec3(a.x, a.y, a.z), Vec3(a.vx, a.vy, a.vz), a.rho, a.p, difference};
      double* const clearance =
          wc.keep_clearances ? wall_clearance_.data() + static_cast<std::size_t>(i) * nwall : nullptr;
      WallHit hits[kMaxWalls];
      const std::size_t nhit = walls_in_reach(wc, wp.x, clearance, hits, queries, inside);
      // A particle between two facing walls closer than the threshold takes the lubrication flow's viscous terms
      // (gap_model.hpp) instead of theirs.
      std::size_t gap1 = nhit, gap2 = nhit;
      if constexpr (Gap) {
        GapRecord rec;
        if (find_gap(hits, nhit, nm, fl.viscosity / fl.density, wp.x, wc.axis_point, gap1, gap2, rec)) {
          rec.particle = i;
          gaps->push_back(rec);
        }
      }
      for (std::size_t hi = 0; hi < nhit; ++hi)
        add_wall_terms<Shift>(wc, hits[hi], Gap && (hi == gap1 || hi == gap2), wp, s, wacc + hits[hi].wall * kWallSums);
      store_particle_sums<Diffuse, Shift, Gap>(s, pc.diff_scale, sums + static_cast<std::size_t>(i) * width);
    }
  }
  add_up_pair_sums<Shift, Gap>();
  double counters[3] = {pairs, static_cast<double>(inside), queries};
  ranks_.sum(counters, 3);
  pairs_ += counters[0];
  inside_solid_ = static_cast<long>(counters[1]);
  wall_queries_ += counters[2];
  if (wc.keep_clearances && !wc.skip_far) {
    clearances_valid_ = true;
    clearance_time_ = t_;
  }
  collect_wall_sums();
  if constexpr (Gap) apply_gap_model();
}

WallContext Simulation::wall_context() const {
  const Numerics& nm = s_.numerics;
  const Fluid& fl = s_.fluid;
  const bool keep_clearances = !wall_clearance_.empty();
  WallContext c{s_.walls,
                table_,
                edge_table_,
                t_,
                2.0 * h_,
                nm.repulsion_r0_over_dx * nm.dx,
                fl.sound_speed * fl.sound_speed / h_,
                2.0 * fl.viscosity,
                mass_,
                fl.background_pressure,
                {},
                {},
                {},
                {},
                keep_clearances,
                keep_clearances && clearances_valid_};
  for (std::size_t w = 0; w < s_.walls.size(); ++w) {
    c.axis_point[w] = s_.walls[w]->axis_point();
    c.axis_dir[w] = s_.walls[w]->axis_direction();
    c.spin[w] = s_.walls[w]->angular_speed() * c.axis_dir[w];
    // Skipping a far wall: a particle has moved less than half the skin since the list was built, and at most that
    // again between the build and the clearances' evaluation (a resumed checkpoint's list was built before it); the
    // surface has moved max_surface_speed() times the time since. Twice that is kept as margin for the wall's
    // tabulated distance, which follows the true one to a small fraction of it.
    c.far[w] = 2.0 * ((list_.radius() - list_.support()) + s_.walls[w]->max_surface_speed() * (t_ - clearance_time_));
  }
  return c;
}

void Simulation::collect_wall_sums() {
  const std::size_t nwall = s_.walls.size();
  const int threads = static_cast<int>(wall_scratch_.size() / std::max<std::size_t>(1, nwall * kWallSums));
  for (std::size_t w = 0; w < nwall; ++w) {
    double sums[kWallSums] = {};
    for (int th = 0; th < threads; ++th) {
      const double* acc = wall_scratch_.data() + (static_cast<std::size_t>(th) * nwall + w) * kWallSums;
      for (int e = 0; e < kWallSums; ++e) sums[e] += acc[e];
    }
    ranks_.sum(sums, kWallSums);
    wall_force_[w] = Vec3(sums[0], sums[1], sums[2]);
    wall_torque_[w] = sums[3];
    wall_torque_parts_[w] = {sums[4], sums[5]};
  }
}

// The threads' blocks are added into the first, then the ranks' partial sums, and the rates are taken from the total;
// every block is left zeroed for the next evaluation.
template <bool Shift, bool Gap>
void Simulation::add_up_pair_sums() {
  auto& p = p_;
  constexpr std::size_t width = pair_sum_width(Shift, Gap), vslot = viscous_slot(Shift);
  const std::size_t block = p.size() * width;
  double* const total = pair_sums_.data();
  const std::size_t blocks = pair_sums_.size() / std::max<std::size_t>(1, block);
  if (blocks > 1) {
#pragma omp parallel for schedule(static) num_threads(threads_)
    for (long k = 0; k < static_cast<long>(block); ++k)
      for (std::size_t b = 1; b < blocks; ++b) {
        total[k] += total[b * block + k];
        total[b * block + k] = 0.0;
      }
  }
  ranks_.sum(total, static_cast<int>(block));

  const double gx = s_.body_force.x(), gy = s_.body_force.y(), gz = s_.body_force.z();
  const double shift_scale = -4.0 * h_ * s_.numerics.shifting_speed * dt_;
  const double max_shift = kMaxShiftOverDx * s_.numerics.dx;
  const long n = static_cast<long>(p.size());
#pragma omp parallel for schedule(static) num_threads(threads_)
  for (long i = 0; i < n; ++i) {
    double* const s = total + static_cast<std::size_t>(i) * width;
    p.drho[i] = s[0];
    p.ax[i] = s[1] + gx;
    p.ay[i] = s[2] + gy;
    p.az[i] = s[3] + gz;
    if constexpr (Shift) {
      // Bounded, as the repulsion is: a particle pressed into a sub-spacing gap moves a little per step.
      const double norm = shift_scale * std::sqrt(s[4] * s[4] + s[5] * s[5] + s[6] * s[6]);
      const double cut = std::abs(norm) > max_shift ? max_shift / std::abs(norm) : 1.0;
      shift_x_[i] = shift_scale * cut * s[4];
      shift_y_[i] = shift_scale * cut * s[5];
      shift_z_[i] = shift_scale * cut * s[6];
    }
    if constexpr (Gap) {
      pair_viscous_x_[i] = s[vslot];
      pair_viscous_y_[i] = s[vslot + 1];
      pair_viscous_z_[i] = s[vslot + 2];
    }
    std::fill(s, s + width, 0.0);
  }
}

// The particle's viscous acceleration along the gap becomes the lubrication flow's. The pair viscous terms it no longer
// feels still act on its neighbours; their reaction, which the gap's fluid passes on, goes to the two walls in equal
// shares, so that the momentum of fluid and walls together is kept.
void Simulation::apply_gap_model() {
  auto& p = p_;
  const double eta = s_.fluid.viscosity, dt = dt_;
  const std::size_t nwall = s_.walls.size(), blocks = gap_records_.size();
  // Each block of records (one per thread of the evaluation) sums its tractions apart; the blocks are added in order
  // afterwards, so the wall sums do not depend on which thread finished first.
  std::vector<double>& sums = gap_wall_sums_;
  std::fill(sums.begin(), sums.end(), 0.0);
#pragma omp parallel for schedule(static, 1) num_threads(threads_)
  for (std::size_t block = 0; block < blocks; ++block) {
    double* const acc = sums.data() + block * 4 * nwall;
    for (const GapRecord& r : gap_records_[block]) {
      const long i = r.particle;
      const Vec3 v(p.vtx[i], p.vty[i], p.vtz[i]);
      const Vec3 removed = r.drag.tangential(Vec3(pair_viscous_x_[i], pair_viscous_y_[i], pair_viscous_z_[i]));
      const Vec3 a = gap_acceleration(r.drag, Vec3(p.ax[i], p.ay[i], p.az[i]) - removed, v, dt);
      p.ax[i] = a.x();
      p.ay[i] = a.y();
      p.az[i] = a.z();
      const double rho = p.rhot[i];
      const GapTractions tr = gap_tractions(r.contact, r.drag, v, mass_ / rho, rho, eta);
      const Vec3 passed_on = 0.5 * mass_ * removed;
      const std::size_t wall[2] = {r.wall1, r.wall2};
      const Vec3 force[2] = {tr.on_wall1 + passed_on, tr.on_wall2 + passed_on}, arm[2] = {r.arm1, r.arm2};
      for (int k = 0; k < 2; ++k) {
        double* const w = acc + 4 * wall[k];
        w[0] += force[k].x();
        w[1] += force[k].y();
        w[2] += force[k].z();
        w[3] += arm[k].cross(force[k]).dot(s_.walls[wall[k]]->axis_direction());
      }
    }
  }
  for (std::size_t w = 0; w < nwall; ++w) {
    double t[4] = {};
    for (std::size_t block = 0; block < blocks; ++block)
      for (int e = 0; e < 4; ++e) t[e] += sums[(block * nwall + w) * 4 + e];
    wall_force_[w] += Vec3(t[0], t[1], t[2]);
    wall_torque_[w] += t[3];
    wall_torque_parts_[w].viscous += t[3];
  }
}

long Simulation::gap_particles() const {
  long n = 0;
  for (const auto& r : gap_records_) n += static_cast<long>(r.size());
  return n;
}

}  // namespace tsesim::sph
