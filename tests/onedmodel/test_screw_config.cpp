#include <gtest/gtest.h>

#include <numbers>

#include "common/config.hpp"
#include "onedmodel/screw.hpp"
#include "support.hpp"

using namespace tsesim::oned;

TEST(ScrewConfig, ShippedScrewsLoadAndUseCatalogNames) {
  const auto nano = load_screw_config(tsesim::config::resolve("nano16_hme", "screws"));
  EXPECT_EQ(nano.machine, "nano16");
  EXPECT_EQ(nano.elements.size(), 21u);
  EXPECT_DOUBLE_EQ(nano.op.speed_rev_s, 2.5);
  // 2 mm x 5 mm capillary: K = 128 L/(π d^4).
  EXPECT_NEAR(nano.die.K_per_m3, 128.0 * 5e-3 / (std::numbers::pi * 16e-12), 1e-6 * nano.die.K_per_m3);
  // Every NANO16 element the screw names is one the library format knows (the test library lists them all).
  const Screw s = build_screw(nano, test::test_library());
  EXPECT_NEAR(s.length_m, 0.4014, 1e-9);
  bool left_handed = false;
  for (const auto& e : s.elements) left_handed |= e.spec.hand == "left";
  EXPECT_TRUE(left_handed);

  const auto micro = load_screw_config(tsesim::config::resolve("micro27_hme", "screws"));
  EXPECT_EQ(micro.machine, "micro27");
  EXPECT_EQ(micro.elements.size(), nano.elements.size());
}

TEST(ScrewConfig, LibraryMachineMustMatch) {
  auto micro = load_screw_config(tsesim::config::resolve("micro27_hme", "screws"));
  try {
    build_screw(micro, test::test_library());
    FAIL() << "a NANO16 library must not feed a MICRO27 screw";
  } catch (const tsesim::config::ConfigError& e) {
    EXPECT_EQ(e.pointer(), "/machine");
  }
}
