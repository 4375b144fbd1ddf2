#pragma once
// Scale-up rules: a process on machine 1 (NANO16, bore D1, speed n1, volume throughput Q1) moved to machine 2
// (MICRO27, bore D2). n in revolutions per second, V* = Q/(n D^3).
//
// Every rule keeps the throughput number, V*2 = V*1, so Q2 = Q1 (D2/D1)^3 (n2/n1): each element then runs at
// the same point of its dimensionless characteristic as its counterpart, and a starved element of equal A1
// has the same fill f = V*/A1. The rules differ in the speed:
//   equal_vstar           n2 = n1 (so Q2 = Q1 (D2/D1)^3): equal V* and, for matching A1, equal fill.
//   equal_tip_speed       n2 = n1 D1/D2: equal peripheral speed π D n (Q2 = Q1 (D2/D1)^2).
//   equal_sme             n2 such that the specific mechanical energy P/ṁ of machine 2 equals machine 1's.
//   equal_residence_time  n2 such that the mean residence time (hold-up / throughput) equals machine 1's.
// The last two are solved with the 1-D model (secant method in ln n). For a Newtonian melt in creeping flow
// every pressure and power of the 1-D model is proportional to n at fixed V* (the die too: Δp = K η Q), so the
// fill profile does not change with n, SME ∝ n exactly and residence time ∝ 1/n up to the melt compression
// in filled zones (κ p: 2 % at 200 bar with κ = 1e-9/Pa, and p ∝ n). The secant's first step assumes exactly
// these powers, so it hits the SME at once and the residence time within a few steps; the iteration is also
// there for viscosity laws that depend on the shear rate.
//
// Why the speed and not the throughput at a given speed: at fixed n, SME(Q) is not monotonic. An element
// that is always full (flow-neutral, left-handed) dissipates about the same power whatever Q, a share per kg
// that falls as 1/Q; a starved element dissipates in proportion to its fill, a share per kg independent of
// Q; a growing filled zone raises it. A target may then be met twice or never. At fixed V*, SME ∝ n and the
// residence time ∝ 1/n: exactly one speed meets any target.
#include <functional>
#include <string>
#include <vector>

#include "onedmodel/screw_config.hpp"

namespace tsesim::oned {

enum class ScaleRule { equal_vstar, equal_tip_speed, equal_sme, equal_residence_time };

const std::vector<ScaleRule>& all_scale_rules();
std::string rule_name(ScaleRule r);        // "equal_vstar", as in file names and tables
std::string rule_definition(ScaleRule r);  // one line: what the rule sets equal and how

struct ProcessMetrics {
  double sme_J_per_kg = 0.0;
  double mean_residence_s = 0.0;
};

// Steady metrics of machine 2 at an operating point (a 1-D model run).
using MetricsAt = std::function<ProcessMetrics(const OperatingPoint&)>;

struct ScaleInput {
  double bore_from_m = 0.0, bore_to_m = 0.0;
  OperatingPoint from;  // n1 and the feed on machine 1
  ProcessMetrics from_metrics;
  // What the solved rules aim for, |ln(metric2 / metric1)|. A run's steady state carries noise of about its
  // steady tolerance in SME and residence time (through the die outflow), so this must stay well above
  // kScaleupSteadyTolerance.
  double tolerance = 1e-8;
};

struct Proposal {
  ScaleRule rule = ScaleRule::equal_vstar;
  OperatingPoint op;
  double residual = 0.0;  // solved rules: |ln(metric2 / metric1)| at op; closed-form rules: 0
  int simulations = 0;    // 1-D model runs the rule took (0: closed form)
};

// The mass imbalance to which a scale-up integrates every steady state: the SME of two exactly similar runs
// differs by about as much (1.2e-7 at the default 1e-7), and the rule solver asks for 1e-8. Not 1e-10: the
// short cells at a zone front resolve the flow only to about 3e-10 of the throughput, for a fill near 1
// holds the pressure to eps/κ.
inline constexpr double kScaleupSteadyTolerance = 1e-9;

// The operating point on machine 2 at V*1 and speed n2 (same melt density, so the feed scales as Q).
OperatingPoint at_equal_vstar(const ScaleInput& in, double speed_rev_s);

Proposal propose(ScaleRule rule, const ScaleInput& in, const MetricsAt& simulate);

}  // namespace tsesim::oned
