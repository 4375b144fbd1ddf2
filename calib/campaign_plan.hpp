#pragma once
// Which operating points an element is run at. An operating point is set by the body force f_z, i.e. by Δp*
// (Δp* = ρ f_z D/(η n), exact); its run measures V* (with an error) and P*. The rule, in rounds, each round
// deciding from every point measured so far:
//   1. Δp* = 0: the drag flow V0 (= A1 for a conveying element).
//   2. A probe at the first target below, placed with the geometric conductance estimate (estimated_conductance)
//      standing in for the unmeasured slope dV*/dΔp*.
//   3. The line V* = a + b Δp* through all measured points gives the back-flow pressure Δp*_0 = -a/b. The targets
//      are Δp*_j = j/(N-1) · overshoot · Δp*_0, j = 1 .. N-1, so the points run from forward flow (V0) to beyond
//      back-flow (V* = (1 - overshoot) V0 = -V0/4 at the last one). Every target with no measured point within
//      `cover` of the target spacing is run, all in one round (they can run side by side on MPI ranks).
//   A probe that took off less than `weak_probe` of V0 (or moved V* the wrong way) says too little about the
//   slope: the next round is one probe `probe_step` times further out instead of the targets.
//   A flow-neutral element (and a conveying one whose V0 is zero within twice its error) has no back-flow point:
//   its targets end where |V*| reaches `neutral_v_star`, from the slope of the line through the origin.
//   4. When every target is covered: if no point reaches back-flow yet (the line was off), one more point at
//      overshoot times the farthest; if the V*(Δp*) line does not fit its points (reduced χ² above
//      `nonlinear_chi2`, V* errors known), one more in the middle of the widest gap. Otherwise the plan is done.
// N is `points`, at least 3 for a line (A1, A2) so that its fit has a degree of freedom, at least 2 for a
// flow-neutral element, whose line through the origin has one with two points (the one at Δp* = 0 tests the
// origin). Probes and the checks of step 4 may add `extra_points` runs beyond N, never more.
#include <span>
#include <string>
#include <vector>

#include "sph/geometry/element_geometry.hpp"

namespace tsesim::calib {

struct PlanPoint {
  double dp_star = 0.0;
  double v_star = 0.0;
  double v_star_stderr = 0.0;  // 0 when unknown
};

struct PlanRule {
  int points = 4;
  double overshoot = 1.25;
  // The |V*| a flow-neutral element is driven to: about twice the V* of the shipped HME operating points
  // (0.012 for NANO16 at 0.5 kg/h and 150/min; scale-up keeps V*), so the characteristic covers them.
  double neutral_v_star = 0.02;
  double weak_probe = 0.15;
  double probe_step = 4.0;
  int extra_points = 2;
  double cover = 0.3;
  double nonlinear_chi2 = 9.0;
};

struct PlanStep {
  std::vector<double> dp_star;  // the points of the next round; empty: the plan is done
  std::string note;             // why (what the round is for, or how the plan ended)
};

// `conductance` > 0: the estimate of -dV*/dΔp* used until two points are measured.
PlanStep plan_next(std::span<const PlanPoint> done, bool neutral, double conductance, const PlanRule& rule);

// The lubrication estimate of the pressure flow: a flat channel of depth H (barrel radius minus root radius) and
// width A_free/H, its pressure gradient along a helix of angle φ (tan φ = T/(π D)), V* = g Δp* with
//   g = A_free H^2 sin^2 φ / (12 D^4).
// T is the pitch of a conveying element and the pitch of the disc tips' helix w · 360°/θ of a kneading block
// (disc width w, stagger θ). It ignores the intermeshing zone and the clearances, so it is only good to a factor
// of a few, which the probe rule absorbs.
double estimated_conductance(const geometry::ElementGeometry& g);

}  // namespace tsesim::calib
