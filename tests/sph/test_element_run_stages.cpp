// The stages of an element run on their own: the scene's fill and packing, the run's start, spin-up, convergence
// control, tracer start and series report, each on made-up series or clocks, without a run of the flow.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "common/errors.hpp"
#include "sph/scene/element_run_stages.hpp"
#include "sph/scene/element_scene.hpp"
#include "support/wide_element.hpp"

namespace tsesim::sph {
namespace {

using tsesim::testing::wide_c15;

ElementRunOptions unpacked() { return tsesim::testing::coarse_wide_run(0); }

const ElementScene& unpacked_scene() {
  static const ElementScene scene = make_element_scene(wide_c15(), unpacked());
  return scene;
}

// The smallest distance of a particle from a wall of the scene, standing at t = 0.
double closest_to_a_wall(const ElementScene& scene) {
  const auto& p = scene.setup.particles;
  double closest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.size(); ++i)
    for (const auto& w : scene.setup.walls)
      closest = std::min(closest, w->sample(Vec3(p.x[i], p.y[i], p.z[i]), 0.0).distance);
  return closest;
}

TEST(ElementRunStages, ThePlainFillIsALatticeAtDxAndPackingMovesItOffTheWallsKeepingEveryParticle) {
  const ElementScene& lattice = unpacked_scene();
  EXPECT_EQ(lattice.initial_density_ratio, 1.0);
  EXPECT_EQ(lattice.initial_spacing, lattice.dx);
  ASSERT_GT(lattice.setup.particles.size(), 1000u);
  const double lattice_closest = closest_to_a_wall(lattice);
  EXPECT_GT(lattice_closest, 0.0);  // every point kept lies in the fluid
  EXPECT_LT(lattice_closest, 0.1 * lattice.dx);  // and some stand next to a curved wall

  ElementScene packed = lattice;
  ElementRunOptions o = unpacked();
  o.packing_steps = 50;
  pack_element_scene(wide_c15(), o, packed);
  EXPECT_EQ(packed.setup.particles.size(), lattice.setup.particles.size());
  EXPECT_GT(closest_to_a_wall(packed), 2.0 * lattice_closest);
}

TEST(ElementRunStages, ADenseFillStartsAboveRho0AndWidensTheGuardsMarginByAsMuch) {
  ElementScene dense = unpacked_scene();
  const double guard = dense.setup.guard.max_density_deviation;
  fill_element_scene(wide_c15(), unpacked(), 1.2, dense);
  EXPECT_GT(dense.initial_density_ratio, 1.1);
  EXPECT_LT(dense.initial_spacing, dense.dx);
  EXPECT_GT(dense.setup.particles.size(), unpacked_scene().setup.particles.size());
  EXPECT_DOUBLE_EQ(dense.setup.guard.max_density_deviation, guard + dense.initial_density_ratio - 1.0);
}

ElementRunControl spin_up_control() {
  ElementRunControl c;
  c.spin_up_revolutions = 0.5;
  c.max_revolutions = 2.0;
  c.min_revolutions = 0.25;
  c.min_relaxation_times = 0.0;
  return c;
}

TEST(ElementRunStages, TheSpinUpCountsTheRevolutionsOfTheFlowARunStartsFromAndAMixingRunHasNone) {
  const ElementRunOptions o = unpacked();
  ElementRunControl c = spin_up_control();
  const auto x = element_run_context(unpacked_scene(), wide_c15(), o, c);
  ASSERT_DOUBLE_EQ(x.rev_time, 0.4);  // 150/min
  EXPECT_DOUBLE_EQ(spin_up_end(x, 0.0), 0.2);
  EXPECT_NEAR(spin_up_end(x, 0.15), 0.05, 1e-15);
  EXPECT_EQ(spin_up_end(x, 0.3), 0.0);
  c.mixing = true;
  EXPECT_EQ(spin_up_end(element_run_context(unpacked_scene(), wide_c15(), o, c), 0.0), 0.0);
}

TEST(ElementRunStages, AFreshRunSamplesFromItsFirstIntervalAndStopsNoEarlierThanTheSpinUpAndItsMinimum) {
  const ElementRunOptions o = unpacked();
  ElementRunControl c = spin_up_control();
  const auto x = element_run_context(unpacked_scene(), wide_c15(), o, c);
  const ElementRunProgress cold = start_element_run(x, 0.0, std::nullopt);
  EXPECT_EQ(cold.next_sample, x.clock.sample);
  EXPECT_EQ(cold.next_check, x.clock.window);
  EXPECT_DOUBLE_EQ(cold.t_end, 0.8);
  EXPECT_DOUBLE_EQ(cold.t_min, 0.2 + 0.1);  // the spin-up, then min_revolutions
  EXPECT_FALSE(cold.warm_start);

  // A warm start from a flow that has run 0.3 s has made the spin-up; its own minimum is in τ.
  const WarmStart warm{10.0, 50.0};
  const ElementRunProgress from_source = start_element_run(x, 0.3, warm);
  EXPECT_EQ(from_source.t_start, 0.3);
  EXPECT_DOUBLE_EQ(from_source.t_min, std::max(0.1, 50.0 * x.clock.relaxation));
  ASSERT_TRUE(from_source.warm_start);
  EXPECT_EQ(from_source.warm_start->from_fz, 10.0);

  c.max_revolutions = 0.5;  // the spin-up's end and a window after it lie beyond the limit
  const auto short_run = element_run_context(unpacked_scene(), wide_c15(), o, c);
  EXPECT_THROW(start_element_run(short_run, 0.0, std::nullopt), InputError);
  EXPECT_NO_THROW(start_element_run(short_run, 0.3, std::nullopt));
}

// A series sampled every 1 ms for 400 ms: far off before 100 ms, then the level with an irregular wobble of 1e-4
// that no window averages away.
ElementRunProgress made_up_series(double v_level, double p_level) {
  ElementRunProgress run;
  for (int k = 1; k <= 400; ++k) {
    const double t = 1e-3 * k, wobble = 1e-4 * std::sin(1.3 * k * k);
    run.result.t.push_back(t);
    run.result.v_star.push_back(t < 0.1 ? 5.0 + 40.0 * t : v_level + wobble);
    run.result.p_star.push_back(t < 0.1 ? 5.0 + 40.0 * t : p_level + wobble);
    run.result.p_star_viscous.push_back(0.5 * run.result.p_star.back());
    run.result.p_star_background.push_back(0.0);
    run.density_deviation.push_back(t < 0.1 ? 0.3 : 0.01);
  }
  return run;
}

TEST(ElementRunStages, AveragingSeesTheSeriesFromTheSpinUpsEndAndHoldsPStarToItsRelativeTolerance) {
  ElementRunProgress run = made_up_series(1.0, 1.0);
  const diag::Tolerance tol{0.01, 2e-4, 3};
  const std::size_t first = analyse_averages(run.result, 0.1, 0.02, tol);
  EXPECT_EQ(first, 99u);  // the sample at 100 ms
  EXPECT_GE(run.result.v.average.t_begin, 0.1);
  EXPECT_NEAR(run.result.v.average.mean, 1.0, 1e-4);
  EXPECT_NEAR(run.result.p.average.mean, 1.0, 1e-4);
  EXPECT_TRUE(run.result.v.converged);
  EXPECT_TRUE(run.result.p.converged);

  // Near 0, V*'s absolute tolerance holds it; P* has none.
  ElementRunProgress near_zero = made_up_series(0.0, 0.0);
  analyse_averages(near_zero.result, 0.1, 0.02, tol);
  EXPECT_TRUE(near_zero.result.v.converged);
  EXPECT_FALSE(near_zero.result.p.converged);
}

TEST(ElementRunStages, ConvergenceControlWaitsForTheSpinUpsEndThenChecksOnceAWindowFromTheEarliestStop) {
  const ElementRunOptions o = unpacked();
  ElementRunControl c;
  c.tolerance = {0.01, 2e-4, 3};
  const auto x = element_run_context(unpacked_scene(), wide_c15(), o, c);
  ElementRunProgress run = made_up_series(1.0, 1.0);
  const double window = x.clock.window, analysed_from = 0.1;
  run.next_check = window;
  run.t_min = 0.3;
  ASSERT_LT(window, 0.1);
  EXPECT_FALSE(check_convergence(x, 0.05, analysed_from, run));  // in the spin-up: no check
  EXPECT_EQ(run.next_check, window);
  EXPECT_FALSE(check_convergence(x, 0.2, analysed_from, run));  // converged, but before the earliest stop
  EXPECT_EQ(run.next_check, 2.0 * window);
  EXPECT_FALSE(run.flow_converged);
  EXPECT_TRUE(run.result.v.converged);
  EXPECT_TRUE(check_convergence(x, 0.35, analysed_from, run));
  EXPECT_TRUE(run.flow_converged);
  EXPECT_FALSE(check_convergence(x, 0.4, analysed_from, run));  // once converged, never checked again
  EXPECT_EQ(run.next_check, 3.0 * window);
}

TEST(ElementRunStages, TracersAreSetAtTheirStartOnceTheFlowHasConvergedAndAtTwiceItWhetherOrNot) {
  const ElementRunOptions o = unpacked();
  ElementRunControl c;
  c.mixing = true;
  c.tracer_start_revolutions = 0.5;  // 0.2 s
  const auto x = element_run_context(unpacked_scene(), wide_c15(), o, c);
  EXPECT_FALSE(tracers_due(x, 0.19, true));
  EXPECT_TRUE(tracers_due(x, 0.21, true));
  EXPECT_FALSE(tracers_due(x, 0.39, false));
  EXPECT_TRUE(tracers_due(x, 0.41, false));
}

TEST(ElementRunStages, TheReportAveragesPStarsPartsAndTakesTheDensityDeviationAfterTheStartUpOnly) {
  const ElementRunOptions o = unpacked();
  ElementRunControl c;
  c.window_relaxation_times = 0.02 / run_clock(wide_c15(), o, c).relaxation;
  const auto x = element_run_context(unpacked_scene(), wide_c15(), o, c);
  ASSERT_NEAR(x.clock.window, 0.02, 1e-12);
  ElementRunProgress run = made_up_series(1.0, 2.0);
  report_series(x, 0.1, run);
  EXPECT_NEAR(run.result.p.average.mean, 2.0, 1e-4);
  EXPECT_NEAR(run.result.p_viscous_mean, 1.0, 1e-4);
  EXPECT_EQ(run.result.p_background_mean, 0.0);
  EXPECT_EQ(run.result.max_density_deviation, 0.01);  // 0.3 in the spin-up
}

}  // namespace
}  // namespace tsesim::sph
