#pragma once
// PNG plots through gnuplot (Debian package gnuplot-nox). The data and the script are kept beside the
// picture, so a person can restyle a plot without rerunning the simulation.
#include <string>

#include "common/output.hpp"

namespace tsesim {

struct PlotResult {
  bool rendered = false;  // false when gnuplot is missing or failed; the script is still written
  std::string message;
};

// Writes `<stem>.gp` into the run folder and renders `<stem>.png` with it. The script must not set the
// terminal or output; this function does. Data files the script reads must already be in the folder.
PlotResult render_plot(RunFolder& folder, const std::string& stem, const std::string& script,
                       int width_px = 1000, int height_px = 700);

// True when a gnuplot with the pngcairo terminal is on PATH.
bool gnuplot_available();

}  // namespace tsesim
