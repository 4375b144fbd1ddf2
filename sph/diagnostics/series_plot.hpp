#pragma once
// One averaged time series (V*, P*, ...) as <stem>.csv (t, value) and <stem>.png with the end of the start-up,
// the whole periods averaged, and the mean with its standard error: what a person checks before trusting a summary.
#include <span>
#include <string>

#include "common/output.hpp"
#include "sph/diagnostics/time_average.hpp"

namespace tsesim::diag {

void write_series_curve(RunFolder& folder, const std::string& stem, const std::string& quantity,
                        std::span<const double> t, std::span<const double> y, const SeriesAnalysis& a);

}  // namespace tsesim::diag
