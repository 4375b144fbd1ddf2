#pragma once
// The particle-pair terms of the rate evaluation (rates.cpp) for one particle i against a batch of its listed
// neighbours, SIMD over the neighbours. The neighbours' data are loaded from the structure-of-arrays particles in
// list order, which is cell order; each term is composed without a branch (a neighbour beyond the support has F = 0,
// so all its terms are zero), and the physics options are template parameters, chosen once per run.
//
// The terms are written, not summed: rates.cpp adds them into i's sums and scatters them to the neighbours' in list
// order, one pair after the other as the scalar loop did, so a run gives the same numbers bit for bit whichever
// instruction set evaluated the terms (the file is built without floating-point contraction, and every expression
// keeps the scalar loop's order of operations).
//
// pair_terms() is compiled for several instruction sets and the first one the processor has is picked when the
// program starts (GCC's target_clones), so the program needs no -march=native and runs on any x86-64.
#include <algorithm>
#include <cmath>

#include "sph/solver/neighbour_list.hpp"

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define TSESIM_PAIR_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define TSESIM_PAIR_CLONES
#endif

namespace tsesim::sph {

// Neighbours per call of pair_terms(): most lists fit in one batch, whose terms stay in the L1 cache.
inline constexpr int kPairBatch = 64;

// Pairs per SIMD group: a 512-bit register of doubles, two of 256 bits.
inline constexpr int kPairLanes = 8;
static_assert(kPairBatch % kPairLanes == 0);

// The run's constants of the pair terms.
struct PairConstants {
  double m;                 // particle mass [kg]
  double inv_h;             // 1/h [1/m]
  double support2;          // (2h)^2 [m2]
  double fscale;            // sigma/h^5 of F = (1/r) dW/dr
  double m_eta2;            // 2 eta m, of the Morris viscosity
  double inv_w_dx;          // 1/w(dx/h), of the artificial pressure
  double diff_scale;        // 2 delta h c m, of the density diffusion
  double eps_neg, eps_pos;  // artificial pressure factors for negative and positive pressures
  int ap_n;                 // artificial pressure exponent
  NearestImage image;
};

// The particles' arrays the terms read: positions, predicted velocities and densities, pressure, 1/rho and p/rho^2.
struct PairInputs {
  const double *x, *y, *z, *vx, *vy, *vz, *rho, *p, *inv_rho, *pr;
};

// Particle i's own values.
struct PairParticle {
  double x, y, z, vx, vy, vz, rho, p, inv_rho, pr;
  double r;  // eps_neg max(-p/rho^2, 0), its share of the artificial pressure under tension
};

// The pressure gradient's form: the sum form for both particles, or under tension control (rates.cpp) the sum form
// for i at p >= 0 or the difference form for i at p < 0, and for each neighbour by its own pressure.
enum class PressureForm { sum, tension_sum, tension_difference };

// The terms of each pair of a batch, one row per term (SIMD stores); i's terms and those its neighbour j takes.
// Rows a template variant does not compute are left unwritten.
struct PairTerms {
  alignas(64) double dr[kPairBatch];       // density rate, the same for i and j
  alignas(64) double diff_i[kPairBatch];   // density diffusion sum of i (before its scale)
  alignas(64) double diff_j[kPairBatch];   // density diffusion rate of j
  alignas(64) double a_i[3][kPairBatch];   // acceleration of i
  alignas(64) double a_j[3][kPairBatch];   // minus the acceleration of j under tension control (else it is a_i)
  alignas(64) double visc[3][kPairBatch];  // viscous share of a_i (minus j's), for the gap model
  alignas(64) double s_i[3][kPairBatch];   // shifting sum of i
  alignas(64) double s_j[3][kPairBatch];   // minus the shifting sum of j
};

// A batch's neighbour values in contiguous rows: the SIMD loops then load whole registers.
struct NeighbourRows {
  alignas(64) double x[kPairBatch], y[kPairBatch], z[kPairBatch], vx[kPairBatch], vy[kPairBatch], vz[kPairBatch],
      rho[kPairBatch], p[kPairBatch], inv_rho[kPairBatch], pr[kPairBatch];
};

// The values of neighbours js[0, n) into `rows`, padded up to `padded` with the first neighbour; the densities only
// for the density diffusion, the pressures only for a tension-control form. Always inlined, so that it is compiled
// for the instruction set of the pair_terms_with() clone that calls it.
template <bool Densities, bool Pressures>
[[gnu::always_inline]] inline void gather_neighbours(const PairInputs& p, const int* js, int n, int padded,
                                                     NeighbourRows& rows) {
  for (int k = 0; k < padded; ++k) {
    const int j = k < n ? js[k] : js[0];
    rows.x[k] = p.x[j];
    rows.y[k] = p.y[j];
    rows.z[k] = p.z[j];
    rows.vx[k] = p.vx[j];
    rows.vy[k] = p.vy[j];
    rows.vz[k] = p.vz[j];
    rows.inv_rho[k] = p.inv_rho[j];
    rows.pr[k] = p.pr[j];
    if constexpr (Densities) rows.rho[k] = p.rho[j];
    if constexpr (Pressures) rows.p[k] = p.p[j];
  }
}

// A batch's separations x_i - x_j, kernel factors F = (1/r) dW/dr, and (W(r)/W(dx))^n of the artificial pressure.
struct KernelRows {
  alignas(64) double sx[kPairBatch], sy[kPairBatch], sz[kPairBatch], F[kPairBatch], fab[kPairBatch], fn[kPairBatch];
};

// The kernel rows of i against the gathered neighbours; a neighbour out of reach (or a filler) gets F = 0. Returns how
// many are within the support. Always inlined, as gather_neighbours() is.
template <class K>
[[gnu::always_inline]] inline int kernel_rows(const PairConstants& c, const PairParticle& a, const NeighbourRows& rows,
                                              int n, int padded, KernelRows& kr) {
  int count = 0;
#pragma omp simd reduction(+ : count)
  for (int k = 0; k < padded; ++k) {
    double dx = a.x - rows.x[k], dy = a.y - rows.y[k], dz = a.z - rows.z[k];
    c.image.apply(dx, dy, dz);
    const double r2 = dx * dx + dy * dy + dz * dz;
    const bool in_reach = k < n && r2 < c.support2;
    count += in_reach ? 1 : 0;
    const double q = std::sqrt(r2) * c.inv_h;
    double wq, fq;
    K::wf(q, wq, fq);
    kr.sx[k] = dx;
    kr.sy[k] = dy;
    kr.sz[k] = dz;
    kr.F[k] = in_reach ? c.fscale * fq : 0.0;
    kr.fab[k] = wq * c.inv_w_dx;
    kr.fn[k] = kr.fab[k];
  }
  // (W(r)/W(dx))^n by n - 1 products, the exponent's loop outside the lanes.
  for (int e = 1; e < c.ap_n; ++e)
#pragma omp simd
    for (int k = 0; k < padded; ++k) kr.fn[k] *= kr.fab[k];
  return count;
}

// The terms of i with neighbours js[0, n), n <= kPairBatch, into `out`; returns how many are within the support.
// The arguments are taken by value: the compiler then knows the stores into `out` leave them alone, and keeps them in
// registers. Internal linkage (static), so that each file including this compiles its own copy with its own flags:
// rates.cpp's (no contraction) must not be swapped by the linker for another file's.
template <class K, bool Diffuse, bool Shift, bool Gap, PressureForm Form>
TSESIM_PAIR_CLONES static int pair_terms_with(const PairConstants c, const PairParticle a, const PairInputs p,
                                              const int* js, int n, PairTerms& out) {
  // The batch is taken whole groups of kPairLanes at a time, the last one filled up with the first neighbour and
  // masked, so that the SIMD loops have no scalar remainder.
  const int padded = (n + kPairLanes - 1) / kPairLanes * kPairLanes;
  NeighbourRows rows;
  gather_neighbours<Diffuse, Form != PressureForm::sum>(p, js, n, padded, rows);
  const double *vx = rows.vx, *vy = rows.vy, *vz = rows.vz, *rho = rows.rho, *pj_ = rows.p, *inv_rho = rows.inv_rho,
               *pr = rows.pr;
  KernelRows kr;
  const int count = kernel_rows<K>(c, a, rows, n, padded, kr);
  const double *sx = kr.sx, *sy = kr.sy, *sz = kr.sz, *Fk = kr.F, *fn = kr.fn;
#pragma omp simd
  for (int k = 0; k < padded; ++k) {
    const double dx = sx[k], dy = sy[k], dz = sz[k], F = Fk[k];
    const double dvx = a.vx - vx[k], dvy = a.vy - vy[k], dvz = a.vz - vz[k];
    // (v_i - v_j).(x_i - x_j) is the same seen from j.
    out.dr[k] = c.m * (dvx * dx + dvy * dy + dvz * dz) * F;
    if constexpr (Diffuse) {
      const double rhoj = rho[k];
      out.diff_i[k] = (a.rho - rhoj) * inv_rho[k] * F;
      out.diff_j[k] = c.diff_scale * (rhoj - a.rho) * a.inv_rho * F;
    }
    const double prj = pr[k];
    // Artificial pressure (Monaghan 2000): R (W(r)/W(dx))^n against particle clumping.
    const double rj = c.eps_neg * std::max(-prj, 0.0);
    // min(p_i, p_j) >= 0 is p_i >= 0 and p_j >= 0 (and false with a NaN). Here and below both candidates are
    // computed before the choice, which is then a blend of two registers.
    const double r_pos = c.eps_pos * (a.pr + prj), r_neg = a.r + rj;
    const double R = std::min(a.pr, prj) >= 0.0 ? r_pos : r_neg;
    const double inv_rhoij = a.inv_rho * inv_rho[k];
    const double sum_form = -c.m * (a.pr + prj + R * fn[k]) * F;
    const double cv = c.m_eta2 * inv_rhoij * F;
    if constexpr (Form != PressureForm::sum) {
      const double pj = pj_[k];
      const double difference_form = -c.m * (pj - a.p) * inv_rhoij * F;
      const double cpi = Form == PressureForm::tension_difference ? difference_form : sum_form;
      const double reversed = -difference_form;
      const double cpj = pj < 0.0 ? reversed : sum_form;
      out.a_i[0][k] = cpi * dx + cv * dvx;
      out.a_i[1][k] = cpi * dy + cv * dvy;
      out.a_i[2][k] = cpi * dz + cv * dvz;
      out.a_j[0][k] = cpj * dx + cv * dvx;
      out.a_j[1][k] = cpj * dy + cv * dvy;
      out.a_j[2][k] = cpj * dz + cv * dvz;
    } else {
      out.a_i[0][k] = sum_form * dx + cv * dvx;
      out.a_i[1][k] = sum_form * dy + cv * dvy;
      out.a_i[2][k] = sum_form * dz + cv * dvz;
    }
    if constexpr (Gap) {
      out.visc[0][k] = cv * dvx;
      out.visc[1][k] = cv * dvy;
      out.visc[2][k] = cv * dvz;
    }
    if constexpr (Shift) {
      const double csi = c.m * inv_rho[k] * F, csj = c.m * a.inv_rho * F;
      out.s_i[0][k] = csi * dx;
      out.s_i[1][k] = csi * dy;
      out.s_i[2][k] = csi * dz;
      out.s_j[0][k] = csj * dx;
      out.s_j[1][k] = csj * dy;
      out.s_j[2][k] = csj * dz;
    }
  }
  return count;
}

// pair_terms_with() for the pressure form `form`, chosen per particle i.
template <class K, bool Diffuse, bool Shift, bool Gap>
static int pair_terms(PressureForm form, const PairConstants& c, const PairParticle& a, const PairInputs& p,
                      const int* js, int n, PairTerms& out) {
  switch (form) {
    case PressureForm::tension_sum:
      return pair_terms_with<K, Diffuse, Shift, Gap, PressureForm::tension_sum>(c, a, p, js, n, out);
    case PressureForm::tension_difference:
      return pair_terms_with<K, Diffuse, Shift, Gap, PressureForm::tension_difference>(c, a, p, js, n, out);
    case PressureForm::sum:
    default:
      return pair_terms_with<K, Diffuse, Shift, Gap, PressureForm::sum>(c, a, p, js, n, out);
  }
}

}  // namespace tsesim::sph
