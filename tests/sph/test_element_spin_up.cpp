// A characteristic run's spin-up (ElementRunControl::spin_up_revolutions): the particle arrangement at the walls
// and in the clearances keeps moving V* and P* for revolutions after the flow has settled, so nothing before the
// spin-up's end is averaged. The clock is the simulation's: a warm start from a flow that has made the spin-up
// averages from its own start.
#include <gtest/gtest.h>

#include <string>

#include "common/errors.hpp"
#include "sph/scene/element_report.hpp"
#include "sph/scene/element_run.hpp"
#include "sph/scene/element_scene.hpp"
#include "support/wide_element.hpp"

namespace tsesim::sph {
namespace {

using tsesim::testing::wide_c15;

ElementRunOptions options() { return tsesim::testing::coarse_wide_run(100); }

// Clocks shrunk to a test's steps: a spin-up of about 20 steps, windows of a few steps, no τ minimum.
ElementRunControl control() {
  ElementRunControl c;
  c.spin_up_revolutions = 5e-4;
  c.max_revolutions = 1.5e-3;
  c.min_relaxation_times = 0.0;
  c.window_relaxation_times = 0.01;
  return c;
}

TEST(ElementRunSpinUp, NothingBeforeTheSpinUpIsAveragedAndAWarmStartCountsItsSourcesRevolutions) {
  const ElementRunOptions o = options();
  const ElementScene scene = make_element_scene(wide_c15(), o);
  const ElementRunControl c = control();
  const double spin_up_s = c.spin_up_revolutions / o.speed_rps;

  Simulation source(scene.setup);
  const ElementRunResult cold = run_element(source, scene, wide_c15(), o, c);
  ASSERT_GT(cold.t.size(), 10u);
  EXPECT_LT(cold.t.front(), spin_up_s);  // the series are written whole
  EXPECT_GE(cold.v.startup.time, spin_up_s);
  EXPECT_GE(cold.p.startup.time, spin_up_s);
  EXPECT_GE(cold.revolutions, c.spin_up_revolutions);

  // Too short for a cold run's spin-up and a window after it, long enough for a run whose source has made the spin-up.
  ElementRunControl short_run = c;
  short_run.max_revolutions = 0.6 * c.spin_up_revolutions;
  Simulation rest(scene.setup);
  try {
    run_element(rest, scene, wide_c15(), o, short_run);
    FAIL() << "a spin-up longer than the run was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--spin-up-rev"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--max-rev"), std::string::npos) << e.what();
  }
  ElementRunOptions o2 = o;
  o2.fz = 80.0;
  const ElementScene scene2 = make_element_scene(wide_c15(), o2);
  Simulation warm_sim(scene2.setup);
  warm_sim.continue_flow_of(source);
  const ElementRunResult warm = run_element(warm_sim, scene2, wide_c15(), o2, short_run, {}, {}, WarmStart{0.0, 0.0});
  ASSERT_FALSE(warm.t.empty());
  EXPECT_LT(warm.v.startup.time, spin_up_s);
  EXPECT_GT(warm.steps, 0);
}

TEST(ElementRunSpinUp, ASpinUpIsACharacteristicRunsInputOnlyWhenSet) {
  const ElementRunOptions o = options();
  const ElementScene scene = make_element_scene(wide_c15(), o);
  ElementRunControl c = control();
  const auto control_of = [&](const ElementRunControl& k) { return element_run_inputs("t/C15", scene, o, k)["control"]; };
  EXPECT_EQ(control_of(c).at("spin_up_revolutions"), c.spin_up_revolutions);
  ElementRunControl none = c;
  none.spin_up_revolutions = 0.0;
  EXPECT_FALSE(control_of(none).contains("spin_up_revolutions"));  // the runs cached before it keep their keys
  c.mixing = true;
  EXPECT_FALSE(control_of(c).contains("spin_up_revolutions"));  // k comes after the tracer start whatever it is
}

}  // namespace
}  // namespace tsesim::sph
