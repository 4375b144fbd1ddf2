#pragma once
// Time series of one run (V*, P*, ...): where the start-up ends, the average over whole geometric periods with a
// standard error, and whether that average is good enough to stop the run.
//
// Start-up rule: MSER-m (White 1997, the marginal standard error rule on batches of m samples). The truncation
// point d minimises Σ_{j>=d} (b_j - mean_{>=d})^2 / (nb - d)^2 over the batch means b_j, searched over the first
// half of the series only (short tails have small spreads by chance); a minimum on the edge of that half means the
// series is still drifting, which the caller sees as `settled == false`. A steady periodic oscillation adds the
// same variance everywhere and does not move d.
//
// Averages: whole periods T = 1/(z n) (the geometry repeats after a turn by 2π/z), counted from the end of the
// start-up; the trailing part period is left out. Every period's mean is one batch; the average is the mean of the
// batch means and the standard error is their standard deviation over sqrt(periods). Samples are taken as equally
// spaced in time, so a period's mean is the plain mean of its samples.
#include <cstddef>
#include <limits>
#include <span>
#include <vector>

namespace tsesim::diag {

struct Startup {
  std::size_t index = 0;  // first sample after the start-up
  double time = 0.0;      // its time
  bool settled = true;    // false when the MSER minimum sits at the edge of the searched half
};

// `batch` samples per MSER batch (5 is the usual choice).
Startup detect_startup(std::span<const double> t, std::span<const double> y, std::size_t batch = 5);

struct PeriodAverage {
  // NaN without a whole period: a run too short to average has no value, not a zero that a fit would take for a
  // measurement with no error.
  double mean = std::numeric_limits<double>::quiet_NaN();
  double stderr_mean = std::numeric_limits<double>::infinity();  // infinite with fewer than two periods
  std::size_t periods = 0;
  double t_begin = 0.0, t_end = 0.0;  // the window actually averaged
  std::vector<double> period_means;
};

// Averages y(t) over the whole periods that start at t_start. Each period must hold at least one sample.
PeriodAverage average_whole_periods(std::span<const double> t, std::span<const double> y, double t_start,
                                    double period);

struct Tolerance {
  double relative = 0.01;       // stderr / |mean|
  double absolute = 0.0;        // stderr alone, for a mean that may be zero (V* of a neutral element at f_z = 0)
  std::size_t min_periods = 3;  // fewer period means give no trustworthy spread
};

// Converged once enough periods are in and stderr <= max(relative |mean|, absolute).
bool converged(const PeriodAverage& a, const Tolerance& tol);

struct SeriesAnalysis {
  Startup startup;
  PeriodAverage average;
  bool converged = false;
};

// Start-up detection, then the whole-period average, then the convergence test: what a run checks once a period.
SeriesAnalysis analyse_series(std::span<const double> t, std::span<const double> y, double period, const Tolerance& tol,
                              std::size_t batch = 5);

}  // namespace tsesim::diag
