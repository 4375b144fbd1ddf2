#include "sph/diagnostics/time_average.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "common/errors.hpp"

namespace tsesim::diag {
namespace {

void check_series(std::span<const double> t, std::span<const double> y) {
  if (t.size() != y.size()) throw InputError(fmt::format("time series: {} times but {} values", t.size(), y.size()));
  for (std::size_t i = 1; i < t.size(); ++i)
    if (!(t[i] > t[i - 1])) throw InputError(fmt::format("time series: times must increase (sample {})", i));
}

}  // namespace

Startup detect_startup(std::span<const double> t, std::span<const double> y, std::size_t batch) {
  check_series(t, y);
  if (batch == 0) throw InputError("MSER batch size must be at least 1");
  const std::size_t nb = y.size() / batch;
  if (nb < 2) return {0, t.empty() ? 0.0 : t.front(), false};
  std::vector<double> b(nb);
  for (std::size_t j = 0; j < nb; ++j) {
    double s = 0.0;
    for (std::size_t i = 0; i < batch; ++i) s += y[j * batch + i];
    b[j] = s / static_cast<double>(batch);
  }
  // Suffix sums of b and b^2 give every tail's sum of squared deviations in O(1); the batch means are shifted by
  // the last one first so that the difference of the two sums does not cancel catastrophically.
  const double shift = b.back();
  double s1 = 0.0, s2 = 0.0;
  std::vector<double> mser(nb);
  for (std::size_t j = nb; j-- > 0;) {
    const double v = b[j] - shift;
    s1 += v;
    s2 += v * v;
    const double m = static_cast<double>(nb - j);
    mser[j] = std::max(0.0, s2 - s1 * s1 / m) / (m * m);
  }
  // Only the first half is searched: short tails have tiny spreads by chance and would always win. A minimum on
  // the edge of that half means the series is still drifting.
  const std::size_t half = nb / 2;
  const auto first = mser.begin();
  const std::size_t cut = static_cast<std::size_t>(std::min_element(first, first + half + 1) - first);
  return {cut * batch, t[cut * batch], cut < half};
}

PeriodAverage average_whole_periods(std::span<const double> t, std::span<const double> y, double t_start,
                                    double period) {
  check_series(t, y);
  if (!(period > 0.0)) throw InputError(fmt::format("averaging period must be positive, got {} s", period));
  PeriodAverage a;
  a.t_begin = t_start;
  a.t_end = t_start;
  if (t.empty()) return a;
  // Times are sums of rounded steps: a sample that lands on a period boundary within 1e-9 periods belongs to the
  // period it opens, and a series that ends on a boundary closes the last period.
  constexpr double kSlack = 1e-9;
  const double span = t.back() - t_start;
  const auto periods = static_cast<std::size_t>(std::floor(span / period + kSlack));
  if (span < 0.0 || periods == 0) return a;
  std::vector<double> sum(periods, 0.0);
  std::vector<std::size_t> count(periods, 0);
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double phase = (t[i] - t_start) / period + kSlack;
    if (phase < 0.0) continue;
    const auto k = static_cast<std::size_t>(std::floor(phase));
    if (k >= periods) continue;
    sum[k] += y[i];
    ++count[k];
  }
  for (std::size_t k = 0; k < periods; ++k) {
    if (count[k] == 0)
      throw InputError(fmt::format("averaging period {} s holds no sample: sample the series more often", period));
    a.period_means.push_back(sum[k] / static_cast<double>(count[k]));
  }
  a.periods = periods;
  a.t_end = t_start + static_cast<double>(periods) * period;
  double m = 0.0;
  for (double v : a.period_means) m += v;
  m /= static_cast<double>(periods);
  a.mean = m;
  if (periods < 2) {
    a.stderr_mean = std::numeric_limits<double>::infinity();
    return a;
  }
  double ss = 0.0;
  for (double v : a.period_means) ss += (v - m) * (v - m);
  a.stderr_mean = std::sqrt(ss / static_cast<double>(periods - 1) / static_cast<double>(periods));
  return a;
}

bool converged(const PeriodAverage& a, const Tolerance& tol) {
  if (a.periods < std::max<std::size_t>(tol.min_periods, 2)) return false;
  return a.stderr_mean <= std::max(tol.relative * std::abs(a.mean), tol.absolute);
}

SeriesAnalysis analyse_series(std::span<const double> t, std::span<const double> y, double period, const Tolerance& tol,
                              std::size_t batch) {
  SeriesAnalysis r;
  r.startup = detect_startup(t, y, batch);
  r.average = average_whole_periods(t, y, r.startup.time, period);
  r.converged = r.startup.settled && converged(r.average, tol);
  return r;
}

}  // namespace tsesim::diag
