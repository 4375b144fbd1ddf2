#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "calib/campaign_plan.hpp"
#include "common/errors.hpp"
#include "oracle.hpp"

using namespace tsesim::calib;
using tsesim::calib::testing::Oracle;

namespace {

struct Driven {
  std::vector<PlanPoint> points;
  std::string note;
  int rounds = 0;
};

// Runs the plan to its end against an exact (or noisy) characteristic, one round at a time.
Driven drive(const Oracle& o, bool neutral, double conductance, const PlanRule& rule = {}, double noise = 0.0,
             unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  Driven d;
  for (; d.rounds < 30; ++d.rounds) {
    const auto step = plan_next(d.points, neutral, conductance, rule);
    if (step.dp_star.empty()) {
      d.note = step.note;
      break;
    }
    for (double dp : step.dp_star) d.points.push_back({dp, o.v_star(dp) + noise * g(rng), o.v_err});
  }
  return d;
}

double min_v(const Driven& d) {
  return std::min_element(d.points.begin(), d.points.end(), [](auto& a, auto& b) { return a.v_star < b.v_star; })->v_star;
}

const Oracle kC15{"C15", 0.09, 9000.0, 0.3, 3000.0};

}  // namespace

TEST(CalibCampaignPlan, ExactConductanceGivesTheFourTargetsInThreeRounds) {
  // Probe at 1.25 A2 / 3 from the estimate, then the line is exact and the targets 2/3 and 3/3 of 1.25 A2 follow.
  const auto d = drive(kC15, false, kC15.A1 / kC15.A2);
  ASSERT_EQ(d.points.size(), 4u);
  EXPECT_EQ(d.rounds, 3);
  const double span = 1.25 * kC15.A2;
  EXPECT_DOUBLE_EQ(d.points[0].dp_star, 0.0);
  EXPECT_NEAR(d.points[1].dp_star, span / 3, 1e-9 * span);
  EXPECT_NEAR(d.points[2].dp_star, 2 * span / 3, 1e-9 * span);
  EXPECT_NEAR(d.points[3].dp_star, span, 1e-9 * span);
  EXPECT_NEAR(min_v(d), -0.25 * kC15.A1, 1e-12);  // beyond back-flow
  EXPECT_NE(d.note.find("done"), std::string::npos) << d.note;
}

TEST(CalibCampaignPlan, ThreePointsWithoutExtrasReachBeyondBackFlow) {
  // f_z = 0, the probe (from an estimate twice too high, so at a quarter of the way) and one more: the one more is
  // the far end, not the middle target.
  PlanRule rule;
  rule.points = 3;
  rule.extra_points = 0;
  const auto d = drive(kC15, false, 2.0 * kC15.A1 / kC15.A2, rule);
  ASSERT_GE(d.points.size(), 2u);
  EXPECT_NEAR(d.points[1].dp_star, 1.25 * kC15.A2 / 4, 1e-9 * kC15.A2);
  ASSERT_EQ(d.points.size(), 3u);
  EXPECT_NEAR(d.points[2].dp_star, 1.25 * kC15.A2, 1e-9 * kC15.A2);
  EXPECT_NEAR(min_v(d), -0.25 * kC15.A1, 1e-12);
}

TEST(CalibCampaignPlan, AnEstimateTenTimesOffEitherWayStillSpansToBeyondBackFlow) {
  for (double off : {10.0, 0.1}) {
    const auto d = drive(kC15, false, off * kC15.A1 / kC15.A2);
    EXPECT_LE(d.points.size(), 6u) << off;  // N + extra_points
    EXPECT_GE(d.points.size(), 4u) << off;
    EXPECT_LT(min_v(d), -0.2 * kC15.A1) << off;
    // The planned targets are all there: a point within 0.3 spacings of each j/3 of 1.25 A2.
    for (int j = 1; j <= 3; ++j) {
      const double t = 1.25 * kC15.A2 * j / 3;
      EXPECT_TRUE(std::any_of(d.points.begin(), d.points.end(),
                              [&](const PlanPoint& p) { return std::abs(p.dp_star - t) <= 0.3 * 1.25 * kC15.A2 / 3; }))
          << "target " << j << " with the estimate off by " << off;
    }
    EXPECT_NE(d.note.find("done"), std::string::npos) << d.note;
  }
}

TEST(CalibCampaignPlan, AWeakProbeIsFollowedByOneFourTimesFarther) {
  const auto d = drive(kC15, false, 10.0 * kC15.A1 / kC15.A2);
  ASSERT_GE(d.points.size(), 3u);
  EXPECT_NEAR(d.points[2].dp_star, 4.0 * d.points[1].dp_star, 1e-9 * d.points[2].dp_star);
}

TEST(CalibCampaignPlan, LeftHandedElementIsDrivenTheOtherWay) {
  // A back-conveying element: V0 < 0, so the opposing force, Δp* and f_z are negative.
  const Oracle lh{"C15-LH", -0.09, -9000.0, -0.3, 3000.0};
  const auto d = drive(lh, false, 0.09 / 9000.0);
  ASSERT_EQ(d.points.size(), 4u);
  for (const auto& p : d.points) EXPECT_LE(p.dp_star, 0.0);
  const auto vmax = std::max_element(d.points.begin(), d.points.end(), [](auto& a, auto& b) { return a.v_star < b.v_star; });
  EXPECT_NEAR(vmax->v_star, 0.25 * 0.09, 1e-12);
}

TEST(CalibCampaignPlan, FlowNeutralElementIsDrivenToTheNeutralThroughput) {
  Oracle k60{"K60"};
  k60.neutral_A0 = 5e4;
  const auto d = drive(k60, true, 1.0 / k60.neutral_A0);
  ASSERT_EQ(d.points.size(), 4u);
  EXPECT_NEAR(min_v(d), -PlanRule{}.neutral_v_star, 1e-12);
  PlanRule two;
  two.points = 2;
  EXPECT_EQ(drive(k60, true, 1.0 / k60.neutral_A0, two).points.size(), 2u);  // the origin and one
  EXPECT_EQ(drive(kC15, false, kC15.A1 / kC15.A2, two).points.size(), 3u);  // a line needs three
}

TEST(CalibCampaignPlan, ConveyingElementWithoutDragFlowIsPlannedThroughTheOrigin) {
  Oracle flat{"K-odd"};
  flat.neutral_A0 = 5e4;
  flat.v_err = 1e-4;  // V* at f_z = 0 is 0 within its error
  const auto d = drive(flat, false, 1.0 / flat.neutral_A0);
  EXPECT_NEAR(min_v(d), -PlanRule{}.neutral_v_star, 1e-12);
  EXPECT_NE(d.note.find("through the origin"), std::string::npos) << d.note;
}

TEST(CalibCampaignPlan, ACurvedCharacteristicGetsPointsInItsWidestGapUpToTheCap) {
  // V* = A1 (1 - x) - 0.3 A1 x^2 with x = Δp*/A2 and small errors: no line fits, so the plan adds points where the
  // gaps are widest until the cap (N + 2), and says that it stopped there.
  Oracle o = kC15;
  o.v_err = 1e-4;
  std::vector<PlanPoint> done;
  std::string note;
  for (int round = 0; round < 30; ++round) {
    const auto step = plan_next(done, false, o.A1 / o.A2, {});
    if (step.dp_star.empty()) {
      note = step.note;
      break;
    }
    for (double dp : step.dp_star) {
      const double x = dp / o.A2;
      done.push_back({dp, o.A1 * (1 - x) - 0.3 * o.A1 * x * x, o.v_err});
    }
  }
  EXPECT_EQ(done.size(), 6u);
  EXPECT_NE(note.find("cap"), std::string::npos) << note;
  EXPECT_NE(note.find("chi2"), std::string::npos) << note;
}

TEST(CalibCampaignPlan, AnElementThatIgnoresPressureEndsAtTheCapUnresolved) {
  Oracle stiff = kC15;
  stiff.A2 = 1e12;  // V* does not move
  const auto d = drive(stiff, false, 1e-5);
  EXPECT_EQ(d.points.size(), 6u);
  EXPECT_NE(d.note.find("unresolved"), std::string::npos) << d.note;
}

TEST(CalibCampaignPlan, NoisyRunsStillEndWithinTheCapBeyondBackFlow) {
  // V* noise of 1 % of A1 with the error stated, as converged SPH runs give.
  Oracle o = kC15;
  o.v_err = 0.01 * o.A1;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const auto d = drive(o, false, 3.0 * o.A1 / o.A2, {}, o.v_err, seed);
    EXPECT_LE(d.points.size(), 6u) << seed;
    EXPECT_LT(min_v(d), 0.0) << seed;
  }
}

TEST(CalibCampaignPlan, RejectsANonPositiveConductance) {
  EXPECT_THROW(plan_next({}, false, 0.0, {}), tsesim::InputError);
  PlanRule one;
  one.points = 1;
  EXPECT_THROW(plan_next({}, false, 1e-5, one), tsesim::InputError);
}
