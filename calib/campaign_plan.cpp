#include "calib/campaign_plan.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "calib/linear_fit.hpp"
#include "common/errors.hpp"

namespace tsesim::calib {
namespace {

void check_rule(double conductance, const PlanRule& r) {
  if (!(conductance > 0.0) || !std::isfinite(conductance))
    throw InputError(fmt::format("operating-point plan: the conductance estimate must be positive, got {}", conductance));
  if (r.points < 2) throw InputError(fmt::format("operating-point plan: at least 2 points, got {}", r.points));
  if (!(r.overshoot > 1.0)) throw InputError("operating-point plan: overshoot must exceed 1 (beyond back-flow)");
  if (!(r.probe_step > 1.0)) throw InputError("operating-point plan: probe_step must exceed 1");
}

// The V*(Δp*) line through the measured points: free, or through the origin. Weighted by the V* errors when
// every point has one.
struct Line {
  double a = 0.0, b = 0.0;
  double reduced_chi2 = 0.0;  // NaN without errors or degrees of freedom
};

Line fit_vstar_line(std::span<const PlanPoint> pts, bool through_origin) {
  std::vector<double> x, y, s;
  bool errors = true;
  for (const auto& p : pts) {
    x.push_back(p.dp_star);
    y.push_back(p.v_star);
    s.push_back(p.v_star_stderr);
    errors = errors && p.v_star_stderr > 0.0;
  }
  if (!errors) s.clear();
  Line l;
  if (through_origin) {
    l.b = fit_through_origin(x, y, s).slope;
  } else {
    const auto f = fit_line(x, y, s);
    l.a = f.intercept;
    l.b = f.slope;
  }
  const double dof = static_cast<double>(pts.size()) - (through_origin ? 1.0 : 2.0);
  l.reduced_chi2 = std::nan("");
  if (errors && dof > 0) {
    double chi2 = 0.0;
    for (const auto& p : pts) chi2 += std::pow((p.v_star - l.a - l.b * p.dp_star) / p.v_star_stderr, 2);
    l.reduced_chi2 = chi2 / dof;
  }
  return l;
}

// The middle of the widest gap between the measured Δp* (the origin included).
double widest_gap_middle(std::span<const PlanPoint> pts) {
  std::vector<double> x;
  for (const auto& p : pts) x.push_back(p.dp_star);
  std::sort(x.begin(), x.end());
  std::size_t best = 0;
  for (std::size_t i = 1; i + 1 < x.size(); ++i)
    if (x[i + 1] - x[i] > x[best + 1] - x[best]) best = i;
  return 0.5 * (x[best] + x[best + 1]);
}

}  // namespace

PlanStep plan_next(std::span<const PlanPoint> done, bool neutral, double conductance, const PlanRule& rule) {
  check_rule(conductance, rule);
  const auto zero = std::find_if(done.begin(), done.end(), [](const PlanPoint& p) { return p.dp_star == 0.0; });
  if (zero == done.end()) return {{0.0}, "drag flow at f_z = 0"};
  const double v0 = zero->v_star;
  // A conveying element whose drag flow is zero within twice its error has no back-flow point to aim at.
  const bool no_drag = !neutral && !(std::abs(v0) > 2.0 * zero->v_star_stderr);
  const bool through_origin = neutral || no_drag;
  const int n_target = std::max(neutral ? 2 : 3, rule.points);
  const std::size_t cap = static_cast<std::size_t>(n_target + rule.extra_points);

  const PlanPoint* far = nullptr;
  for (const auto& p : done)
    if (p.dp_star != 0.0 && (!far || std::abs(p.dp_star) > std::abs(far->dp_star))) far = &p;

  // The scale of V* the targets are placed against, and the Δp* of the last target.
  const double scale = through_origin ? rule.neutral_v_star : v0;
  double span = 0.0;
  Line line;
  if (!far) {
    span = through_origin ? rule.neutral_v_star / conductance : rule.overshoot * v0 / conductance;
  } else {
    line = fit_vstar_line(done, through_origin);
    const double removed = -line.b * far->dp_star / scale;  // fraction of the V* scale the farthest point took off
    if (!(removed >= rule.weak_probe)) {
      if (done.size() >= cap) return {{}, fmt::format("stopped at the cap of {} runs: the slope is still unresolved", cap)};
      return {{rule.probe_step * far->dp_star},
              fmt::format("probe {}x farther: the last took off {:.3g} of V* = {:.3g}", rule.probe_step, removed, scale)};
    }
    span = through_origin ? -rule.neutral_v_star / line.b : rule.overshoot * (-line.a / line.b);
  }
  const double spacing = std::abs(span) / (n_target - 1);
  std::vector<double> want;
  std::string why;
  for (int j = 1; j < n_target; ++j) {
    const double t = span * j / (n_target - 1);
    const bool covered = std::any_of(done.begin(), done.end(),
                                     [&](const PlanPoint& p) { return std::abs(p.dp_star - t) <= rule.cover * spacing; });
    if (!covered) want.push_back(t);
    if (!far) break;  // only the probe until a slope is measured
  }
  if (!want.empty()) {
    why = far ? fmt::format("targets up to dp* = {:.4g} ({})", span,
                            through_origin ? fmt::format("|V*| = {:g}", rule.neutral_v_star)
                                           : fmt::format("{} x back-flow", rule.overshoot))
              : "probe from the conductance estimate";
  } else if (!through_origin &&
             std::none_of(done.begin(), done.end(), [&](const PlanPoint& p) { return p.v_star * v0 < 0.0; })) {
    want.push_back(rule.overshoot * far->dp_star);
    why = "no point beyond back-flow yet";
  } else if (line.reduced_chi2 > rule.nonlinear_chi2) {
    want.push_back(widest_gap_middle(done));
    why = fmt::format("the line misses its points (reduced chi2 {:.3g}): one in the widest gap", line.reduced_chi2);
  } else {
    return {{}, fmt::format("done: {} points{}", done.size(),
                            no_drag ? ", V* at f_z = 0 is zero within its error (fitted as through the origin)" : "")};
  }
  if (done.size() >= cap) return {{}, fmt::format("stopped at the cap of {} runs, still wanted: {}", cap, why)};
  // Where the cap leaves room for fewer than the targets, the farthest go first: a characteristic must reach beyond
  // back-flow, and the gap left in between costs the fit less than a missing end.
  const std::size_t room = cap - done.size();
  if (want.size() > room) {
    std::stable_sort(want.begin(), want.end(), [](double a, double b) { return std::abs(a) > std::abs(b); });
    want.resize(room);
  }
  return {want, why};
}

double estimated_conductance(const geometry::ElementGeometry& g) {
  const auto d = g.derived();
  const auto& e = g.element();
  const double D = g.machine().barrel_bore;
  const double pitch = e.type == geometry::ElementType::conveying ? e.pitch
                                                                  : e.disc_width * 2.0 * std::numbers::pi / e.stagger;
  const double tan_phi = pitch / (std::numbers::pi * D);
  const double sin2 = tan_phi * tan_phi / (1.0 + tan_phi * tan_phi);
  return d.free_area * d.channel_depth * d.channel_depth * sin2 / (12.0 * std::pow(D, 4));
}

}  // namespace tsesim::calib
