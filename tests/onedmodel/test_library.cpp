#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

#include "common/config.hpp"
#include "onedmodel/mixing_rate_key.hpp"
#include "support.hpp"

using namespace tsesim::oned;
using tsesim::config::ConfigError;

namespace {

// Writes the test library with one substitution applied, so each case breaks exactly one thing.
std::string variant(const std::string& from, const std::string& to) {
  std::ifstream in(test::data_path("test_library.json"));
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  // One file per test process and call: ctest runs the tests of this file side by side.
  static int calls = 0;
  const auto path = std::filesystem::temp_directory_path() /
                    ("tsesim_test_library_variant_" + std::to_string(::getpid()) + "_" + std::to_string(++calls) + ".json");
  std::ofstream(path) << text;
  return path.string();
}

void expect_error_at(const std::string& path, const std::string& pointer) {
  try {
    load_library(path);
    FAIL() << "expected a ConfigError at " << pointer;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.pointer(), pointer) << e.what();
  }
}

}  // namespace

TEST(ElementLibrary, LoadsTheTestLibraryInSIUnits) {
  const auto& lib = test::test_library();
  EXPECT_EQ(lib.machine.flights, 3);
  EXPECT_DOUBLE_EQ(lib.machine.bore_m, 16.3095e-3);
  const ElementSpec* k60 = lib.find("K60");
  ASSERT_NE(k60, nullptr);
  EXPECT_TRUE(k60->ch.pressure_neutral);
  EXPECT_DOUBLE_EQ(k60->length_m, 28.8e-3);
  EXPECT_NEAR(k60->free_volume_m3, 2589.178e-9, 1e-15);
  // A flow-neutral element: no drag, pressure flow 1/A0 per unit Δp*.
  EXPECT_EQ(k60->ch.drag_number(), 0.0);
  EXPECT_DOUBLE_EQ(k60->ch.conductance_number(), 1.0 / 10000.0);
  EXPECT_EQ(lib.find("C99"), nullptr);
}

TEST(ElementLibrary, LeftHandedTwinIsTheMirrorImage) {
  const auto& lib = test::test_library();
  const auto& rh = lib.find("C15")->ch;
  const auto& lh = lib.find("C15-LH")->ch;
  // Mirror z -> -z: Δp*_LH(V*) = -Δp*_RH(-V*), P*_LH(V*) = P*_RH(-V*), for any V*.
  for (double v : {-0.1, 0.0, 0.03, 0.2}) {
    EXPECT_NEAR(lh.pressure_number(v), -rh.pressure_number(-v), 1e-9);
    EXPECT_NEAR(lh.power_number(v), rh.power_number(-v), 1e-9);
  }
  EXPECT_DOUBLE_EQ(lh.drag_number(), -rh.drag_number());
  EXPECT_DOUBLE_EQ(lh.conductance_number(), rh.conductance_number());
}

TEST(ElementLibrary, RejectsALeftHandedElementWithRightHandedSigns) {
  expect_error_at(variant("\"A1\": -0.09", "\"A1\": 0.09"), "/elements/5/characteristic/A1");
}

TEST(ElementLibrary, RejectsFreeVolumeThatIsNotAreaTimesLength) {
  // Table 3.1's K60 with its listed 14.4 mm length.
  expect_error_at(variant("\"length_mm\": 28.8", "\"length_mm\": 14.4"), "/elements/4/V_free_mm3");
}

TEST(ElementLibrary, RejectsUnknownKeysAndWrongSchema) {
  expect_error_at(variant("\"A_free_mm2\"", "\"A_fre_mm2\": 1, \"A_free_mm2\""), "/elements/0/A_fre_mm2");
  expect_error_at(variant("tsesim-element-library/1", "tsesim-element-library/0"), "/schema");
  expect_error_at(variant("\"flow_neutral\": true", "\"flow_neutral\": false"), "/elements/4/characteristic/A1");
}

TEST(ElementLibrary, AShortTermOrUnresolvedRateIsReadButIsNoMixingKind) {
  // A run that ended before long-term mixing leaves k_<kind>_short_term: validated, and not a kind of its own.
  const auto lib = load_library(variant("\"k_cross\": 0.04,", "\"k_cross\": 0.04, \"k_quarter_short_term\": 0.2,"));
  EXPECT_EQ(lib.elements.front().mixing.count("k_quarter_short_term"), 0u);
  const auto unresolved =
      load_library(variant("\"k_cross\": 0.04,", "\"k_cross\": 0.04, \"k_quarter_unresolved\": -0.01,"));
  EXPECT_EQ(unresolved.elements.front().mixing.count("k_quarter_unresolved"), 0u);
  EXPECT_EQ(lib.elements.front().mixing.count("k_cross"), 1u);
  expect_error_at(variant("\"k_cross\": 0.04,", "\"k_cross\": 0.04, \"k_quarter_short_term\": -0.2,"),
                  "/elements/0/mixing/k_quarter_short_term");
}

TEST(MixingRateKey, TheCalibratorsNamesReadBackAsTheirKindAndStanding) {
  for (const RateStanding s : kRateStandings) {
    const std::string key = mixing_rate_key("quarter", s);
    for (const std::string& name : {key, key + "_stderr"}) {
      const auto parsed = parse_mixing_rate_key(name);
      ASSERT_TRUE(parsed) << name;
      EXPECT_EQ(parsed->kind, "quarter") << name;
      EXPECT_EQ(parsed->standing, s) << name;
      EXPECT_EQ(parsed->is_stderr, name != key) << name;
    }
  }
  EXPECT_EQ(mixing_rate_key("axial", RateStanding::long_term), "k_axial");
  EXPECT_EQ(mixing_rate_key("axial", RateStanding::unresolved), "k_axial_unresolved");
  // Not a rate: no k_ prefix, or nothing of a kind left once the suffixes are off.
  for (const char* other : {"note", "kappa", "k_", "k__unresolved", "k__stderr"})
    EXPECT_FALSE(parse_mixing_rate_key(other)) << other;
}

TEST(ElementLibrary, AConveyingElementOfConstantPowerHasB0InPlaceOfItsPowerLine) {
  // C15-LH with a flat power: B0 for either hand, the pressure line kept.
  const std::string line = "\"B1\": -0.3,\n        \"B2\": 3000";
  const auto lib = load_library(variant(line, "\"power_constant\": true, \"B0\": 2900"));
  const auto& ch = lib.find("C15-LH")->ch;
  EXPECT_TRUE(ch.power_constant);
  EXPECT_FALSE(ch.pressure_neutral);
  for (double v : {-0.2, 0.0, 0.1}) EXPECT_DOUBLE_EQ(ch.power_number(v), 2900.0);
  EXPECT_DOUBLE_EQ(ch.drag_number(), -0.09);
  // Without the flag the line is required; a power line beside B0 is an unknown key; a flow-neutral element
  // cannot have a power line.
  expect_error_at(variant(line, "\"B0\": 2900"), "/elements/5/characteristic/B1");
  expect_error_at(variant(line, "\"power_constant\": true, \"B0\": 2900, \"B1\": -0.3"),
                  "/elements/5/characteristic/B1");
  expect_error_at(variant("\"flow_neutral\": true", "\"flow_neutral\": true, \"power_constant\": false"),
                  "/elements/4/characteristic/power_constant");
}
