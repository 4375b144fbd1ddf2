#pragma once
// Weakly compressible SPH (Bauer 2016 Ch. 3) with the half-space wall model (docs/architecture.md §5) and its quarter-space
// extension next to sharp edges (edge_table.hpp). A Simulation owns the particles and advances them with the
// modified velocity Verlet scheme (Eqs. 3.14-3.22); observers read what the last rate evaluation left behind, so
// querying them costs nothing extra.
#include <array>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sph/geometry/wall.hpp"
#include "sph/solver/box.hpp"
#include "sph/solver/particles.hpp"
#include "sph/solver/rank_split.hpp"
#include "sph/solver/settings.hpp"
#include "sph/solver/edge_table.hpp"
#include "sph/solver/neighbour_list.hpp"
#include "sph/solver/wall_table.hpp"

namespace tsesim::sph {

using Vec3 = Eigen::Vector3d;

// Walls per scene; the per-wall constants of the rate evaluation live on the stack.
inline constexpr std::size_t kMaxWalls = 16;

// The most a particle is shifted in one step (Numerics::shifting_speed), in dx: a regular flow's shift is a
// thousandth of that; a particle squeezed into a sub-spacing clearance would otherwise jump.
inline constexpr double kMaxShiftOverDx = 0.05;

// Below this many particles per thread the fork/join of a step costs more than the work it shares (measured: 1,000
// particles ran 9x slower on 2 busy cores than on one). With the neighbour lists, on 2 idle cores, C10 and C15 at
// dx = 0.4 mm (3,591 and 6,784 particles) ran 1.6 and 1.7 times as fast on 2 threads as on one.
inline constexpr std::size_t kParticlesPerThread = 1500;

struct Setup {
  Box box;
  geometry::WallSet walls;
  Fluid fluid;
  Numerics numerics;
  GuardLimits guard;
  Vec3 body_force = Vec3::Zero();  // [m/s2]
  double particle_mass = 0.0;      // [kg]; 0: rho0 dx^3
  // [m3]; > 0: after every step all densities are scaled by one factor so that Σ m/ρ is this volume. A fully filled
  // domain with rigid walls keeps its volume, which the continuity equation with wall terms does only roughly; the
  // common factor leaves the density differences, and so the forces, as they are.
  double fluid_volume = 0.0;
  // Initial positions (and labels); velocities start at zero unless set, density at rho0.
  Particles particles;
};

// The limits of Eqs. 3.23-3.25 for these settings [s].
struct TimeStepLimits {
  double cfl, viscous, body_force;
  double smallest() const;
};
TimeStepLimits time_step_limits(const Fluid& f, const Numerics& n, const Vec3& body_force);

// The most time steps one run may take. The longest calibration runs take some 1e6; an input that makes the time
// step absurdly small (a body force of 1e300 m/s^2) would need far more, and is refused before the run starts.
inline constexpr double kMaxRunSteps = 1e9;

// The row of one particle's sums in the per-thread pair sums: drho, a, and with shifting the shift sum, padded to one
// cache line so that the write to the pair's second particle touches one line. With the gap model the row also keeps
// its pair viscous terms apart (three more from viscous_slot, padded).
constexpr std::size_t pair_sum_width(bool shift, bool gap) { return shift ? (gap ? 12 : 8) : (gap ? 8 : 4); }
constexpr std::size_t viscous_slot(bool shift) { return shift ? 7 : 4; }

// The walls, tables, frames and constants the wall terms of one rate evaluation read (rates.cpp).
struct WallContext;

class Simulation {
 public:
  explicit Simulation(Setup setup);
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  void step();
  // Throws InputError when `duration` seconds of simulated time (what `what` asks for) take more than kMaxRunSteps
  // steps; the message gives the estimate and the time-step limits that set dt.
  void require_steps_within_limit(double duration, const std::string& what) const;
  double time() const { return t_; }
  long steps() const { return step_; }
  double dt() const { return dt_; }
  double h() const { return h_; }
  double mass() const { return mass_; }
  const Setup& setup() const { return s_; }
  const Particles& particles() const { return p_; }
  int ranks() const { return ranks_.ranks(); }
  // A stop request (signal) seen by any rank, so that all ranks stop at the same step.
  bool any_rank(bool flag) const { return ranks_.any(flag); }
  // Tracer labels may be set at any time: they ride with the particles and never act on the flow.
  std::vector<std::int32_t>& labels() { return p_.label; }
  // Scales every velocity by `keep` (0 ≤ keep ≤ 1): the damping of a packing run.
  void damp_velocities(double keep);
  // Sets every density to ρ0, so that the pressure is p_bg everywhere: the constant-pressure forces of packing.
  void reset_densities();

  // Force [N] and torque about the wall's axis [N m] that the fluid exerts on wall k, at time(): the reaction of the
  // wall's pressure and repulsion forces on the fluid, and the traction of the symmetric viscous stress.
  const Vec3& wall_force(std::size_t k) const { return wall_force_[k]; }
  double wall_torque(std::size_t k) const { return wall_torque_[k]; }
  // The viscous part of wall_torque(k), and the part of the uniform p_bg in its quadrature (whose exact value on a
  // closed wall is zero).
  struct TorqueParts {
    double viscous = 0.0, background = 0.0;
  };
  const TorqueParts& wall_torque_parts(std::size_t k) const { return wall_torque_parts_[k]; }
  Vec3 mean_velocity() const;
  double kinetic_energy() const;
  double max_density_deviation() const;

  // Work counters since construction (or since the checkpoint that was resumed).
  double pair_interactions() const { return pairs_; }
  double particle_steps() const { return static_cast<double>(step_) * static_cast<double>(p_.size()); }
  // Neighbour list builds since construction (one at the start, then one whenever the skin is used up).
  long neighbour_list_builds() const { return list_.rebuilds(); }
  // Wall queries (one particle, one wall) since construction; without a skin one per particle, wall and step.
  double wall_queries() const { return wall_queries_; }
  // Particles the gap model took at the last rate evaluation (0 with the model off).
  long gap_particles() const;

  // A warm start (docs/architecture.md §7 idea 5): the particles and time of `source`, a simulation of the same scene and
  // numerics, under this one's body force, from which the next steps go on as from a start; the step count and work
  // counters stay this simulation's. Throws InputError when `source` has other particles or another spacing.
  void continue_flow_of(const Simulation& source);

  // Binary checkpoint of the complete state; load() requires the same setup (particle count, numerics).
  void save_checkpoint(const std::filesystem::path& path) const;
  void load_checkpoint(const std::filesystem::path& path);

 private:
  void evaluate_rates();
  void rebuild_list();
  // A start from the particles' state: the predicted values of the first step equal it, the lists and rates are
  // built from it.
  void start_from_state();
  template <class K, bool Diffuse, bool Shift, bool Gap>
  void evaluate_rates_with();
  WallContext wall_context() const;
  template <bool Shift, bool Gap>
  void add_up_pair_sums();
  // The threads' wall sums of the last evaluation, added in thread order and over the ranks, into the walls' force
  // and torque.
  void collect_wall_sums();
  // The gap model's accelerations and wall tractions for the particles the last evaluation found in a gap.
  void apply_gap_model();
  void check_stability();
  void hold_volume();
  std::array<double, 12> fingerprint() const;

  Setup s_;
  Particles& p_;
  NeighbourList list_;
  WallTable table_;
  EdgeTable edge_table_;  // empty unless a wall has edges
  RankSplit ranks_;
  double h_, mass_, dt_, t_ = 0.0;
  long step_ = 0;
  int threads_ = 1;
  double pairs_ = 0.0;
  double last_kinetic_ = 0.0;
  long inside_solid_ = 0;
  std::vector<Vec3> wall_force_;
  std::vector<double> wall_torque_;
  std::vector<TorqueParts> wall_torque_parts_;
  static constexpr int kWallSums = 6;  // force (3), torque, its viscous and background parts
  std::vector<double> wall_scratch_;   // per-thread wall sums
  // Per-thread sums of each particle's terms (pair_sum_width); zero between evaluations.
  std::vector<double> pair_sums_;
  std::vector<double> pr_, inv_rho_;  // p/rho^2 and 1/rho of the current evaluation
  // How far beyond the kernel's reach each particle was from each wall [m] at the first evaluation after the list was
  // built (clearance_time_); until the next build a particle moves less than half the skin, so a wall farther than that
  // plus its surface's travel is still out of reach and is not queried. Kept only with a skin.
  std::vector<double> wall_clearance_;
  double clearance_time_ = 0.0, wall_queries_ = 0.0;
  bool clearances_valid_ = false;
  std::vector<double> shift_x_, shift_y_, shift_z_;  // the next step's particle shifts [m]; empty when off
  bool gap_enabled_ = false;
  std::vector<std::vector<GapRecord>> gap_records_;  // per thread, of the last evaluation
  std::vector<double> pair_viscous_x_, pair_viscous_y_, pair_viscous_z_;  // [m/s2]; empty with the gap model off
  std::vector<double> gap_wall_sums_;  // per block of records and wall: the gap tractions' force and torque
};

}  // namespace tsesim::sph
