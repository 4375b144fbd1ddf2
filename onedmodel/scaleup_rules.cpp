#include "onedmodel/scaleup_rules.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

namespace tsesim::oned {

namespace {

// Enough for any smooth law; a Newtonian melt needs one or two runs.
constexpr int kMaxSimulations = 30;
// Within this many tolerances of the target, a step that makes the metric look non-monotonic is taken for the
// runs' steady-state noise, not for a failure of the rule.
constexpr double kNoiseFactor = 100.0;

struct Target {
  double ProcessMetrics::*metric;
  double slope;  // d ln(metric) / d ln(n) at fixed V* for a Newtonian melt: the secant's first slope
  const char* what;
};

Target target_of(ScaleRule r) {
  if (r == ScaleRule::equal_sme) return {&ProcessMetrics::sme_J_per_kg, 1.0, "specific mechanical energy"};
  return {&ProcessMetrics::mean_residence_s, -1.0, "mean residence time"};
}

// Secant method on g(x) = ln(metric(e^x) / target), x = ln n2, from x = ln n1.
Proposal solve_speed(ScaleRule rule, const ScaleInput& in, const MetricsAt& simulate) {
  const Target t = target_of(rule);
  const double goal = in.from_metrics.*t.metric;
  Proposal p;
  p.rule = rule;
  // The speed of each run is kept as evaluated, so the answer is exactly one of the runs (the first at n1 itself).
  const auto g = [&](double n) {
    ++p.simulations;
    const double r = std::log(simulate(at_equal_vstar(in, n)).*t.metric / goal);
    spdlog::debug("{}: n = {:.12g} rpm, ln(metric/target) = {:.3e}", rule_name(rule), 60.0 * n, r);
    return r;
  };
  double x0 = std::log(in.from.speed_rev_s), g0 = g(in.from.speed_rev_s);
  double best_n = in.from.speed_rev_s, best_g = g0;
  double x1 = x0 - g0 / t.slope;
  while (std::abs(best_g) > in.tolerance) {
    if (p.simulations >= kMaxSimulations)
      throw std::runtime_error(fmt::format("rule {}: the {} is still {:.3g} (relative) off after {} 1-D model runs",
                                           rule_name(rule), t.what, best_g, p.simulations));
    const double n_try = std::exp(x1), g1 = g(n_try);
    if (std::abs(g1) < std::abs(best_g)) {
      best_n = n_try;
      best_g = g1;
    }
    const double slope = (g1 - g0) / (x1 - x0);
    // Every law the model knows makes the metric monotonic in n at fixed V*. A slope of the other sign close
    // to the target means the steps have reached the steady-state noise of the runs (the best point is then
    // as good as it gets); far from it, the metric is not monotonic and the rule has no unique answer.
    if (!(slope * t.slope > 0.0)) {
      if (std::abs(best_g) < kNoiseFactor * in.tolerance) break;
      throw std::runtime_error(fmt::format("rule {}: the {} is not monotonic in the speed at fixed V* near {:.4g} rpm",
                                           rule_name(rule), t.what, 60.0 * n_try));
    }
    x0 = x1;
    g0 = g1;
    x1 -= g1 / slope;
  }
  p.op = at_equal_vstar(in, best_n);
  p.residual = std::abs(best_g);
  return p;
}

}  // namespace

const std::vector<ScaleRule>& all_scale_rules() {
  static const std::vector<ScaleRule> rules{ScaleRule::equal_vstar, ScaleRule::equal_tip_speed, ScaleRule::equal_sme,
                                            ScaleRule::equal_residence_time};
  return rules;
}

std::string rule_name(ScaleRule r) {
  switch (r) {
    case ScaleRule::equal_vstar: return "equal_vstar";
    case ScaleRule::equal_tip_speed: return "equal_tip_speed";
    case ScaleRule::equal_sme: return "equal_sme";
    case ScaleRule::equal_residence_time: return "equal_residence_time";
  }
  throw std::logic_error("unknown scale rule");
}

std::string rule_definition(ScaleRule r) {
  switch (r) {
    case ScaleRule::equal_vstar: return "n2 = n1, Q2 = Q1 (D2/D1)^3: equal V* (and equal fill where A1 matches)";
    case ScaleRule::equal_tip_speed: return "n2 = n1 D1/D2, Q2 = Q1 (D2/D1)^2: equal tip speed pi D n at equal V*";
    case ScaleRule::equal_sme: return "n2 solved with the 1-D model for equal specific mechanical energy at equal V*";
    case ScaleRule::equal_residence_time: return "n2 solved with the 1-D model for equal mean residence time at equal V*";
  }
  throw std::logic_error("unknown scale rule");
}

OperatingPoint at_equal_vstar(const ScaleInput& in, double speed_rev_s) {
  const double r = in.bore_to_m / in.bore_from_m;
  return {in.from.feed_kg_s * (r * r * r) * (speed_rev_s / in.from.speed_rev_s), speed_rev_s};
}

Proposal propose(ScaleRule rule, const ScaleInput& in, const MetricsAt& simulate) {
  switch (rule) {
    case ScaleRule::equal_vstar: return {rule, at_equal_vstar(in, in.from.speed_rev_s), 0.0, 0};
    case ScaleRule::equal_tip_speed:
      return {rule, at_equal_vstar(in, in.from.speed_rev_s * in.bore_from_m / in.bore_to_m), 0.0, 0};
    case ScaleRule::equal_sme:
    case ScaleRule::equal_residence_time: return solve_speed(rule, in, simulate);
  }
  throw std::logic_error("unknown scale rule");
}

}  // namespace tsesim::oned
