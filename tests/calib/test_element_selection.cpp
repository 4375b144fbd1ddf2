#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "calib/campaign_plan.hpp"
#include "calib/element_selection.hpp"
#include "common/config.hpp"
#include "common/errors.hpp"

using namespace tsesim::calib;

namespace {
const std::vector<std::string> kCatalog{"C10", "C15", "C15-LH", "K60"};
}

TEST(CalibElementSelection, LeftHandedElementsComeFromTheirTwins) {
  const auto s = select_elements({"C15-LH", "K60"}, kCatalog, false);
  EXPECT_EQ(s.library, (std::vector<std::string>{"C15", "C15-LH", "K60"}));  // the twin just before
  EXPECT_EQ(s.simulate, (std::vector<std::string>{"C15", "K60"}));            // the -LH is not simulated
  EXPECT_EQ(s.mirrored_from.at("C15-LH"), "C15");
  // With the check, an -LH that has a config is simulated too; one without (C10-LH) cannot be.
  const auto c = select_elements({"C10-LH", "C15", "C15-LH"}, kCatalog, true);
  EXPECT_EQ(c.library, (std::vector<std::string>{"C10", "C10-LH", "C15", "C15-LH"}));
  EXPECT_EQ(c.simulate, (std::vector<std::string>{"C10", "C15", "C15-LH"}));
}

TEST(CalibElementSelection, UnknownElementsAreRejected) {
  EXPECT_THROW(select_elements({"C20"}, kCatalog, false), tsesim::InputError);
  EXPECT_THROW(select_elements({"C20-LH"}, kCatalog, false), tsesim::InputError);
  EXPECT_THROW(machine_catalog(tsesim::config::config_root(), "no_such_machine"), tsesim::InputError);
}

TEST(CalibElementSelection, ShippedCatalogsHoldTheShippedScrewsElements) {
  const auto nano = machine_catalog(tsesim::config::config_root(), "nano16");
  for (const char* id : {"C10", "C15", "C15-LH", "C20", "K30", "K60"})
    EXPECT_NE(std::find(nano.begin(), nano.end(), id), nano.end()) << id;
  const auto micro = machine_catalog(tsesim::config::config_root(), "micro27");
  const auto s = select_elements({"C20", "C30", "C30-LH", "C40", "K45", "K90"}, micro, false);
  EXPECT_EQ(s.library.size(), 6u);
}

TEST(CalibElementSelection, ConductanceEstimateGrowsWithPitch) {
  // The flat-channel estimate scales with sin^2 of the helix angle: C10 < C15 < C20 at equal depth and area.
  double last = 0.0;
  for (const char* id : {"C10", "C15", "C20"}) {
    const double g = estimated_conductance(tsesim::geometry::ElementGeometry::load(std::string("nano16/") + id));
    EXPECT_GT(g, last) << id;
    last = g;
  }
  const double k60 = estimated_conductance(tsesim::geometry::ElementGeometry::load("nano16/K60"));
  EXPECT_TRUE(k60 > 0.0 && std::isfinite(k60));
}
