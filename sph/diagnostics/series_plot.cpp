#include "sph/diagnostics/series_plot.hpp"

#include <cmath>

#include <fmt/format.h>

#include "common/errors.hpp"
#include "common/plot.hpp"

namespace tsesim::diag {

void write_series_curve(RunFolder& folder, const std::string& stem, const std::string& quantity,
                        std::span<const double> t, std::span<const double> y, const SeriesAnalysis& a) {
  if (t.size() != y.size()) throw InputError(fmt::format("series curve: {} times but {} values", t.size(), y.size()));
  std::string csv = fmt::format("t_s,{}\n", quantity);
  for (std::size_t i = 0; i < t.size(); ++i) csv += fmt::format("{:.9g},{:.9g}\n", t[i], y[i]);
  folder.write_text(stem + ".csv", csv);

  const auto& av = a.average;
  std::string window;
  if (av.periods > 0)
    window = fmt::format(
        "set object 1 rect from {:.9g}, graph 0 to {:.9g}, graph 1 fc rgb '#e8f0ff' fs solid noborder behind\n",
        av.t_begin, av.t_end);
  const std::string band =
      av.periods > 0 && std::isfinite(av.stderr_mean)
          ? fmt::format(
                ", {0:.9g} w l lc rgb 'black' t 'mean {0:.5g} +- {1:.2g}', {2:.9g} w l dt 2 lc rgb 'black' "
                "notitle, {3:.9g} w l dt 2 lc rgb 'black' notitle",
                av.mean, av.stderr_mean, av.mean - av.stderr_mean, av.mean + av.stderr_mean)
          : "";
  const std::string script = fmt::format(
      "set datafile separator ','\nset key bottom right\nset xlabel 'time t (s)'\nset ylabel '{0}'\n"
      "set title '{0}: start-up until {1:.4g} s (MSER), {2} whole periods averaged{3}'\n"
      "set arrow from {1:.9g}, graph 0 to {1:.9g}, graph 1 nohead dt 3 lc rgb 'red'\n{4}"
      "plot '{5}.csv' u 1:2 w l lc rgb '#1f77b4' t '{0}'{6}\n",
      quantity, a.startup.time, av.periods, a.converged ? ", converged" : ", not converged", window, stem, band);
  render_plot(folder, stem, script);
}

}  // namespace tsesim::diag
