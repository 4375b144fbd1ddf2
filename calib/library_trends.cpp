#include "calib/library_trends.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include <fmt/format.h>

#include "calib/linear_fit.hpp"
#include "calib/characteristic_fit.hpp"

namespace tsesim::calib {
namespace {

using nlohmann::json;

constexpr double kSignificance = 2.0;  // combined standard errors

Estimate coefficient(const json& element, const char* key) {
  const auto& c = element.at("characteristic");
  const std::string err = std::string(key) + "_stderr";
  return {c.value(key, std::nan("")), c.contains(err) ? c[err].get<double>() : 0.0};
}

std::string show(const Estimate& e) { return fmt::format("{:.4g} ± {:.2g}", e.value, e.stderr_value); }

double geometry_number(const json& element, const char* key) {
  const auto& g = element.value("geometry", json::object());
  return g.contains(key) && g[key].is_number() ? g[key].get<double>() : std::nan("");
}

bool is_right_conveying(const json& e) {
  return e.at("type") == "conveying" && e.at("hand") == "right" && std::isfinite(geometry_number(e, "pitch_mm"));
}

bool has_own_gaps(const json& e) {
  return std::isfinite(geometry_number(e, "screw_screw_clearance_mm")) ||
         std::isfinite(geometry_number(e, "screw_barrel_clearance_mm"));
}

// The verdict on steps a -> b that should all go `up` (or down), each step a pair of estimates.
std::string verdict(const std::vector<std::pair<Estimate, Estimate>>& steps, bool up) {
  if (steps.empty()) return "not checkable";
  bool all = true;
  for (const auto& [a, b] : steps) {
    const double d = (up ? 1.0 : -1.0) * (b.value - a.value);
    const double s = std::hypot(a.stderr_value, b.stderr_value);
    if (d < -kSignificance * s) return "fails";
    all = all && d > kSignificance * s;
  }
  return all ? "holds" : "not significant";
}

TrendCheck pitch_trend(const json& lib, const char* key, bool up) {
  std::vector<const json*> group;
  for (const auto& e : lib.at("elements"))
    if (is_right_conveying(e) && !has_own_gaps(e) && !e.at("characteristic").at("flow_neutral").get<bool>())
      group.push_back(&e);
  std::sort(group.begin(), group.end(),
            [](const json* a, const json* b) { return geometry_number(*a, "pitch_mm") < geometry_number(*b, "pitch_mm"); });
  TrendCheck t{fmt::format("{} {} with pitch", key, up ? "grows" : "falls"), "", ""};
  std::vector<std::pair<Estimate, Estimate>> steps;
  for (std::size_t i = 0; i < group.size(); ++i) {
    const Estimate e = coefficient(*group[i], key);
    t.evidence += fmt::format("{}{} (pitch {:g} mm) {}", i ? (up ? " < " : " > ") : "", group[i]->at("name").get<std::string>(),
                              geometry_number(*group[i], "pitch_mm"), show(e));
    if (i) steps.emplace_back(coefficient(*group[i - 1], key), e);
  }
  t.verdict = verdict(steps, up);
  if (group.size() < 2) t.evidence = "needs two right-handed conveying elements of different pitch";
  return t;
}

// A free line V* = a + b dp* through the fit points, weighted by the V* errors when all have one.
TrendCheck origin_trend(const json& lib) {
  TrendCheck t{"flow-neutral elements pass through the origin", "not checkable", ""};
  std::vector<std::string> verdicts;
  for (const auto& e : lib.at("elements")) {
    if (!e.at("characteristic").at("flow_neutral").get<bool>()) continue;
    std::vector<double> dp, v, s;
    bool errors = true;
    for (const auto& p : e.value("fit_points", json::array())) {
      if (!p.contains("dp_star") || !p.contains("V_star") || !p["V_star"].is_number()) continue;
      dp.push_back(p["dp_star"].get<double>());
      v.push_back(p["V_star"].get<double>());
      const double err = p.contains("V_star_stderr") && p["V_star_stderr"].is_number() ? p["V_star_stderr"].get<double>() : 0.0;
      s.push_back(err);
      errors = errors && err > 0.0;
    }
    const std::string name = e.at("name").get<std::string>();
    if (!t.evidence.empty()) t.evidence += "; ";
    const bool distinct = std::adjacent_find(dp.begin(), dp.end(), std::not_equal_to<>()) != dp.end();
    if (dp.size() < (errors ? 2u : 3u) || !distinct) {
      t.evidence += fmt::format("{}: too few fit points for a free line", name);
      continue;
    }
    if (!errors) s.clear();
    const LineFit f = fit_line(dp, v, s);
    const double sa = std::sqrt(f.var_intercept);
    const bool holds = std::abs(f.intercept) <= kSignificance * sa;
    verdicts.push_back(holds ? "holds" : "fails");
    t.evidence += fmt::format("{}: free line V*(dp* = 0) = {:.3g} ± {:.2g} ({} points), A0 = {}", name, f.intercept, sa,
                              dp.size(), show(coefficient(e, "A0")));
  }
  if (!verdicts.empty())
    t.verdict = std::all_of(verdicts.begin(), verdicts.end(), [](const std::string& x) { return x == "holds"; }) ? "holds" : "fails";
  if (t.evidence.empty()) t.evidence = "the library has no flow-neutral element";
  return t;
}

TrendCheck gap_trend(const json& lib) {
  const auto& m = lib.at("machine");
  const double s0 = m.value("screw_screw_clearance_mm", std::nan(""));
  const double b0 = 0.5 * (m.at("barrel_bore_mm").get<double>() - m.at("screw_outer_diameter_mm").get<double>());
  TrendCheck t{"the smaller gap raises A2 and B2", "", ""};
  std::vector<std::pair<Estimate, Estimate>> steps;
  for (const auto& small : lib.at("elements")) {
    if (!is_right_conveying(small) || !has_own_gaps(small)) continue;
    const double s = std::isfinite(geometry_number(small, "screw_screw_clearance_mm")) ? geometry_number(small, "screw_screw_clearance_mm") : s0;
    const double b = std::isfinite(geometry_number(small, "screw_barrel_clearance_mm")) ? geometry_number(small, "screw_barrel_clearance_mm") : b0;
    if (!(s <= s0 && b <= b0 && (s < s0 || b < b0))) continue;
    for (const auto& base : lib.at("elements")) {
      if (!is_right_conveying(base) || has_own_gaps(base) ||
          geometry_number(base, "pitch_mm") != geometry_number(small, "pitch_mm"))
        continue;
      for (const char* key : {"A2", "B2"}) {
        steps.emplace_back(coefficient(base, key), coefficient(small, key));
        t.evidence += fmt::format("{}{} {} {} -> {} {} (gaps {:g}/{:g} mm -> {:g}/{:g} mm)", t.evidence.empty() ? "" : "; ",
                                  key, base.at("name").get<std::string>(), show(coefficient(base, key)),
                                  small.at("name").get<std::string>(), show(coefficient(small, key)), s0, b0, s, b);
      }
    }
  }
  t.verdict = verdict(steps, true);
  if (steps.empty()) t.evidence = "needs a conveying element with smaller gaps and one of the same pitch with the machine's";
  return t;
}

std::string cell(const json& e, const char* key) {
  const auto& c = e.at("characteristic");
  return c.contains(key) ? show(coefficient(e, key)) : "-";
}

}  // namespace

std::vector<TrendCheck> trend_checks(const json& library) {
  return {pitch_trend(library, "A1", true), pitch_trend(library, "A2", false), origin_trend(library),
          gap_trend(library)};
}

std::string library_table(const json& library) {
  std::string s = fmt::format("{:<8} {:<9} {:<7} {:>6}  {:<20} {:<20} {:<20} {:<20} {:<20} {:<20} {:>6} {:>6}  {}\n",
                              "element", "type", "hand", "L mm", "A1", "A2", "B1", "B2", "A0", "B0", "R2 dp", "R2 P",
                              "k per rev (axial cross quarter)");
  for (const auto& e : library.at("elements")) {
    const auto& c = e.at("characteristic");
    std::string k;
    const auto& mix = e.value("mixing", json::object());
    for (const char* kind : {"k_axial", "k_cross", "k_quarter"})
      k += mix.contains(kind) ? fmt::format("{:.3g} ", mix[kind].get<double>()) : "- ";
    s += fmt::format("{:<8} {:<9} {:<7} {:>6.4g}  {:<20} {:<20} {:<20} {:<20} {:<20} {:<20} {:>6} {:>6}  {}\n",
                     e.at("name").get<std::string>(), e.at("type").get<std::string>(), e.at("hand").get<std::string>(),
                     e.at("length_mm").get<double>(), cell(e, "A1"), cell(e, "A2"), cell(e, "B1"), cell(e, "B2"),
                     cell(e, "A0"), cell(e, "B0"),
                     c.contains("r2_pressure") ? fmt::format("{:.4f}", c["r2_pressure"].get<double>()) : "-",
                     c.contains("r2_power") ? fmt::format("{:.4f}", c["r2_power"].get<double>()) : "-", k);
  }
  return s;
}

}  // namespace tsesim::calib
