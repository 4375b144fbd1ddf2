#include "sph/diagnostics/summary.hpp"

#include <cmath>

#include "sph/diagnostics/dimensionless.hpp"

namespace tsesim::diag {
namespace {

nlohmann::json series_json(const SeriesAnalysis& a) {
  return {{"startup_time_s", a.startup.time}, {"settled", a.startup.settled}, {"average_from_s", a.average.t_begin},
          {"average_to_s", a.average.t_end},  {"periods", a.average.periods}, {"converged", a.converged}};
}

}  // namespace

nlohmann::json element_summary(const SeriesAnalysis& v_star, double dp_star, const SeriesAnalysis& p_star) {
  const double v = v_star.average.mean, p = p_star.average.mean;
  nlohmann::json j;
  j["V_star"] = v;
  j["V_star_stderr"] = v_star.average.stderr_mean;
  j["dp_star"] = dp_star;
  j["P_star"] = p;
  j["P_star_stderr"] = p_star.average.stderr_mean;
  j["P_pump_star"] = pumping_power_star(v, dp_star);
  j["P_pump_star_stderr"] = std::abs(dp_star) * v_star.average.stderr_mean;
  j["efficiency"] = p != 0.0 ? pumping_efficiency(v, dp_star, p) : std::nan("");
  j["converged"] = v_star.converged && p_star.converged;
  j["V_star_series"] = series_json(v_star);
  j["P_star_series"] = series_json(p_star);
  return j;
}

nlohmann::json segregation_json(const Segregation& s, const BoxRule& rule, double box_m) {
  return {{"S", s.S},
          {"S_species", s.S_species},
          {"mean_concentration", s.mean_concentration},
          {"S_random_mixture", s.S_random},
          {"mean_count", s.mean_count},
          {"box_mm", box_m * 1e3},
          {"rule", describe(rule, box_m)},
          {"boxes",
           {{"total", s.boxes.total},
            {"accepted", s.boxes.accepted},
            {"rejected_empty", s.boxes.empty},
            {"rejected_cut_by_wall", s.boxes.cut_by_wall},
            {"rejected_too_few", s.boxes.too_few},
            {"rejected_too_many", s.boxes.too_many}}}};
}

nlohmann::json decay_fit_json(const DecayFit& f) {
  nlohmann::json segments = nlohmann::json::array();
  for (const auto& s : f.segments)
    segments.push_back(
        {{"first", s.first}, {"last", s.last}, {"k", s.k}, {"k_stderr", s.k_stderr}, {"S0", s.S0}, {"r2", s.r2}});
  return {{"k1", f.k1()},
          {"k2", f.k2()},
          {"k3", f.k3()},
          {"breaks_N", f.breaks_N},
          {"segments", segments},
          {"points_used", f.used},
          {"points_excluded", f.excluded},
          {"sse_lnS", f.sse},
          {"bic", f.bic},
          {"model", "ln S = ln S0 - k N per segment, segments not joined, breaks by exhaustive search, count by BIC"}};
}

}  // namespace tsesim::diag
