#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "calib/characteristic_fit.hpp"
#include "calib/mirror.hpp"
#include "common/errors.hpp"

using namespace tsesim::calib;

TEST(CalibMirror, FitOfMirroredPointsIsTheMirroredFit) {
  // The twin's flow is the mirror image: every point maps to (-V*, -Δp*, P*). Fitting those must give exactly what
  // mirror_to_other_hand makes of the right-handed fit, errors included.
  std::mt19937 rng(3);
  std::normal_distribution<double> g(0.0, 0.05);
  std::vector<OperatingPoint> right, left;
  for (double v : {0.02, 0.1, 0.17, 0.24}) {
    const OperatingPoint q{v, 10 * (1 - v / 0.28) + g(rng), 7 * (1 - v / 0.8) + g(rng), 0.02, 0.004};
    right.push_back(q);
    left.push_back({-q.v_star, -q.dp_star, q.p_star, q.p_star_stderr, q.v_star_stderr});
  }
  const auto m = mirror_to_other_hand(fit_characteristic(right, false));
  const auto l = fit_characteristic(left, false);
  EXPECT_LT(m.A1.value, 0.0);  // the twin conveys backwards
  for (auto [a, b] : {std::pair{m.A1, l.A1}, {m.A2, l.A2}, {m.B1, l.B1}, {m.B2, l.B2}}) {
    EXPECT_NEAR(a.value, b.value, 1e-12 * std::abs(b.value));
    EXPECT_NEAR(a.stderr_value, b.stderr_value, 1e-9 * b.stderr_value + 1e-15);
  }
  EXPECT_NEAR(m.r2_pressure, l.r2_pressure, 1e-12);
}

TEST(CalibMirror, MappingSignsAndRoundTrip) {
  Characteristic c;
  c.A1 = {0.3, 0.01}, c.A2 = {12, 0.2}, c.B1 = {0.9, 0.05}, c.B2 = {8, 0.1};
  const auto m = mirror_to_other_hand(c);
  EXPECT_DOUBLE_EQ(m.A1.value, -0.3);
  EXPECT_DOUBLE_EQ(m.A2.value, -12);
  EXPECT_DOUBLE_EQ(m.B1.value, -0.9);
  EXPECT_DOUBLE_EQ(m.B2.value, 8);
  EXPECT_DOUBLE_EQ(m.A1.stderr_value, 0.01);
  const auto back = mirror_to_other_hand(m);
  EXPECT_DOUBLE_EQ(back.A1.value, 0.3);
  EXPECT_DOUBLE_EQ(back.A2.value, 12);
  EXPECT_DOUBLE_EQ(back.B1.value, 0.9);
  Characteristic n;
  n.neutral = true;
  n.A0 = {40, 1}, n.B0 = {6, 0.1};
  EXPECT_DOUBLE_EQ(mirror_to_other_hand(n).A0.value, 40);
  EXPECT_DOUBLE_EQ(mirror_to_other_hand(n).B0.value, 6);
}

TEST(CalibMirror, StaggerOfTheTwinAndTheNeutralRule) {
  EXPECT_DOUBLE_EQ(mirror_stagger_deg(30, 3), 90);   // K30 of three flights mirrors to K90
  EXPECT_DOUBLE_EQ(mirror_stagger_deg(-30, 3), 30);  // -30 is 90
  EXPECT_DOUBLE_EQ(mirror_stagger_deg(45, 2), 135);
  EXPECT_DOUBLE_EQ(mirror_stagger_deg(mirror_stagger_deg(45, 2), 2), 45);
  EXPECT_TRUE(is_flow_neutral(ElementKind::kneading, 60, 3));
  EXPECT_TRUE(is_flow_neutral(ElementKind::kneading, 90, 2));
  EXPECT_TRUE(is_flow_neutral(ElementKind::kneading, 0, 3));
  EXPECT_TRUE(is_flow_neutral(ElementKind::kneading, 120, 3));  // ≡ 0
  EXPECT_FALSE(is_flow_neutral(ElementKind::kneading, 30, 3));
  EXPECT_FALSE(is_flow_neutral(ElementKind::kneading, 45, 2));
  EXPECT_FALSE(is_flow_neutral(ElementKind::conveying, 60, 3));
  EXPECT_THROW(mirror_stagger_deg(30, 0), tsesim::InputError);
}
