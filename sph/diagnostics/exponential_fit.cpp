#include "sph/diagnostics/exponential_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "common/errors.hpp"

namespace tsesim::diag {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Prefix sums of the moments of (x, y), centred on the data's means so that the differences keep their digits.
class Moments {
 public:
  Moments(const std::vector<double>& x, const std::vector<double>& y) : sx_(1), sy_(1), sxx_(1), sxy_(1), syy_(1) {
    for (double v : x) cx_ += v / static_cast<double>(x.size());
    for (double v : y) cy_ += v / static_cast<double>(y.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double a = x[i] - cx_, b = y[i] - cy_;
      sx_.push_back(sx_.back() + a);
      sy_.push_back(sy_.back() + b);
      sxx_.push_back(sxx_.back() + a * a);
      sxy_.push_back(sxy_.back() + a * b);
      syy_.push_back(syy_.back() + b * b);
    }
  }

  struct Line {
    double slope, intercept, sse, syy, sxx;
  };

  // Least-squares line through samples [i, j).
  Line line(std::size_t i, std::size_t j) const {
    const double n = static_cast<double>(j - i);
    const double mx = (sx_[j] - sx_[i]) / n, my = (sy_[j] - sy_[i]) / n;
    const double sxx = (sxx_[j] - sxx_[i]) - n * mx * mx;
    const double sxy = (sxy_[j] - sxy_[i]) - n * mx * my;
    const double syy = (syy_[j] - syy_[i]) - n * my * my;
    const double slope = sxy / sxx;
    const double sse = std::max(0.0, syy - slope * sxy);
    return {slope, (my + cy_) - slope * (mx + cx_), sse, syy, sxx};
  }

 private:
  double cx_ = 0.0, cy_ = 0.0;
  std::vector<double> sx_, sy_, sxx_, sxy_, syy_;
};

struct Split {
  std::vector<std::size_t> starts;  // segment starts, then the end
  double sse = std::numeric_limits<double>::infinity();
};

// Every split of [0, n) into `segments` runs of at least m samples; the one with the smallest total SSE.
Split best_split(const Moments& mom, std::size_t n, std::size_t segments, std::size_t m) {
  Split best;
  auto sse = [&](std::size_t i, std::size_t j) { return mom.line(i, j).sse; };
  if (segments == 1) return {{0, n}, sse(0, n)};
  if (segments == 2) {
    for (std::size_t b = m; b + m <= n; ++b) {
      const double s = sse(0, b) + sse(b, n);
      if (s < best.sse) best = {{0, b, n}, s};
    }
    return best;
  }
  for (std::size_t b1 = m; b1 + 2 * m <= n; ++b1)
    for (std::size_t b2 = b1 + m; b2 + m <= n; ++b2) {
      const double s = sse(0, b1) + sse(b1, b2) + sse(b2, n);
      if (s < best.sse) best = {{0, b1, b2, n}, s};
    }
  return best;
}

DecayFit make_fit(const Moments& mom, const std::vector<double>& x, const Split& split, std::size_t excluded,
                  double resolution) {
  DecayFit f;
  f.used = x.size();
  f.excluded = excluded;
  f.sse = split.sse;
  std::vector<Moments::Line> lines;
  for (std::size_t s = 0; s + 1 < split.starts.size(); ++s) {
    const std::size_t i = split.starts[s], j = split.starts[s + 1];
    const auto l = mom.line(i, j);
    lines.push_back(l);
    const double dof = static_cast<double>(j - i) - 2.0;
    DecaySegment seg;
    seg.first = i;
    seg.last = j - 1;
    seg.k = -l.slope;
    seg.S0 = std::exp(l.intercept);
    seg.k_stderr = dof > 0 ? std::sqrt(l.sse / dof / l.sxx) : kNaN;
    seg.r2 = l.syy > 0.0 ? 1.0 - l.sse / l.syy : 1.0;
    f.segments.push_back(seg);
  }
  for (std::size_t s = 0; s + 1 < lines.size(); ++s) {
    const double lo = x[f.segments[s].last], hi = x[f.segments[s + 1].first];
    const double ds = lines[s].slope - lines[s + 1].slope;
    const double cross = ds != 0.0 ? (lines[s + 1].intercept - lines[s].intercept) / ds : 0.5 * (lo + hi);
    f.breaks_N.push_back(std::clamp(std::isfinite(cross) ? cross : 0.5 * (lo + hi), lo, hi));
  }
  const double n = static_cast<double>(x.size());
  const double p = 3.0 * static_cast<double>(lines.size()) - 1.0;
  f.bic = n * std::log(std::max(split.sse, n * resolution * resolution) / n) + p * std::log(n);
  return f;
}

struct Prepared {
  std::vector<double> x, y;
  std::size_t excluded = 0;
};

Prepared prepare(std::span<const double> N, std::span<const double> S, const DecayFitOptions& opt) {
  if (N.size() != S.size()) throw InputError(fmt::format("decay fit: {} N but {} S values", N.size(), S.size()));
  if (opt.min_points < 2) throw InputError("decay fit: a segment needs at least 2 points");
  Prepared p;
  for (std::size_t i = 0; i < N.size(); ++i) {
    if (i > 0 && !(N[i] > N[i - 1])) throw InputError(fmt::format("decay fit: N must increase (sample {})", i));
    if (!(S[i] > opt.min_S) || !std::isfinite(S[i])) {
      ++p.excluded;
      continue;
    }
    p.x.push_back(N[i]);
    p.y.push_back(std::log(S[i]));
  }
  return p;
}

DecayFit fit_with(const Prepared& p, std::size_t breaks, const DecayFitOptions& opt) {
  const std::size_t segments = breaks + 1;
  if (p.x.size() < segments * opt.min_points)
    throw InputError(fmt::format("decay fit: {} usable points cannot hold {} segments of {} points", p.x.size(),
                                 segments, opt.min_points));
  const Moments mom(p.x, p.y);
  return make_fit(mom, p.x, best_split(mom, p.x.size(), segments, opt.min_points), p.excluded, opt.resolution);
}

}  // namespace

double DecayFit::k1() const { return segments.size() >= 2 ? segments.front().k : kNaN; }
double DecayFit::k2() const { return segments.size() == 3 ? segments[1].k : kNaN; }
double DecayFit::k3() const { return segments.empty() ? kNaN : segments.back().k; }

DecayFit fit_segregation_decay_fixed(std::span<const double> N, std::span<const double> S, std::size_t breaks,
                                     const DecayFitOptions& opt) {
  if (breaks > 2) throw InputError(fmt::format("decay fit: at most 2 breaks, asked for {}", breaks));
  return fit_with(prepare(N, S, opt), breaks, opt);
}

DecayFit fit_segregation_decay(std::span<const double> N, std::span<const double> S, const DecayFitOptions& opt) {
  const Prepared p = prepare(N, S, opt);
  if (p.x.size() < opt.min_points) {
    DecayFit none;
    none.used = p.x.size();
    none.excluded = p.excluded;
    none.sse = none.bic = kNaN;
    return none;
  }
  DecayFit best = fit_with(p, 0, opt);
  for (std::size_t b = 1; b <= std::min<std::size_t>(opt.max_breaks, 2); ++b) {
    if (p.x.size() < (b + 1) * opt.min_points) break;
    DecayFit f = fit_with(p, b, opt);
    if (f.bic < best.bic) best = std::move(f);
  }
  return best;
}

}  // namespace tsesim::diag
