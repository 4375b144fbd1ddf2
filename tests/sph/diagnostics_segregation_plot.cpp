#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "common/plot.hpp"
#include "sph/diagnostics/segregation_plot.hpp"

using namespace tsesim::diag;
namespace fs = std::filesystem;

TEST(DiagnosticsSegregationPlot, CurveHoldsTheDataAndTheFittedModel) {
  std::vector<double> N, S;
  for (int i = 0; i <= 40; ++i) {
    N.push_back(0.1 * i);
    S.push_back(N.back() < 1.5 ? std::exp(-2 * N.back()) : std::exp(-3.0 - 0.4 * (N.back() - 1.5)));
  }
  const auto fit = fit_segregation_decay(N, S);
  ASSERT_EQ(fit.segments.size(), 2u);
  // Either side of the break the model is the segment's own exponential.
  EXPECT_NEAR(fitted_segregation(fit, 0.5), std::exp(-1.0), 1e-9);
  EXPECT_NEAR(fitted_segregation(fit, 3.0), std::exp(-3.6), 1e-9);

  const fs::path dir = fs::temp_directory_path() / "tsesim_test_segregation_plot";
  fs::remove_all(dir);
  tsesim::RunFolder folder(dir, "test", {"test"});
  write_segregation_curve(folder, "S_axial", "axial", N, S, fit, 0.19);
  std::ifstream in(dir / "S_axial.csv");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "N,S,S_fit");
  int rows = 0;
  while (std::getline(in, line)) {
    double n, s, f;
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf", &n, &s, &f), 3);
    EXPECT_NEAR(f, s, 1e-8 * s);  // exact data: the model goes through every point
    ++rows;
  }
  EXPECT_EQ(rows, 41);
  EXPECT_TRUE(fs::exists(dir / "S_axial.gp"));
  if (tsesim::gnuplot_available()) {
    EXPECT_TRUE(fs::exists(dir / "S_axial.png"));
  }
  fs::remove_all(dir);
}

TEST(DiagnosticsSegregationPlot, AFitWithoutSegmentsLeavesTheModelColumnEmpty) {
  const std::vector<double> N{0.0, 0.5}, S{0.8, 0.3};
  const DecayFit none;
  EXPECT_TRUE(std::isnan(fitted_segregation(none, 0.2)));
  const fs::path dir = fs::temp_directory_path() / "tsesim_test_segregation_plot_none";
  fs::remove_all(dir);
  tsesim::RunFolder folder(dir, "test", {"test"});
  write_segregation_curve(folder, "S_cross", "cross", N, S, none, std::nan(""));
  std::ifstream in(dir / "S_cross.csv");
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  EXPECT_EQ(row, "0,0.8,nan");
  fs::remove_all(dir);
}
