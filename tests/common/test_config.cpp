// The validation layer: each kind of error names the file, the JSON pointer and what was expected.
#include <gtest/gtest.h>

#include "common/config.hpp"

using tsesim::config::ConfigError;
using tsesim::config::Node;
using tsesim::config::parse;
using tsesim::config::Range;

namespace {

ConfigError capture(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no ConfigError thrown";
  return ConfigError("", "", "");
}

const char* kDoc = R"({"name": "C15", "pitch_mm": 15.0, "flights": 3, "hand": "right",
  "elements": [{"length_mm": 10}, {"length_mm": -1}], "nested": {"gap_mm": 0.15}})";

}  // namespace

TEST(Config, ReadsValidValues) {
  Node n = parse(kDoc, "c15.json");
  EXPECT_EQ(n.string("name"), "C15");
  EXPECT_DOUBLE_EQ(n.number("pitch_mm", Range::positive()), 15.0);
  EXPECT_EQ(n.integer("flights", 1, 3), 3);
  EXPECT_EQ(n.choice("hand", {"right", "left"}), "right");
  EXPECT_DOUBLE_EQ(n.number_or("missing_mm", 2.5), 2.5);
  EXPECT_DOUBLE_EQ(n.object("nested").number("gap_mm"), 0.15);
  auto els = n.objects("elements");
  ASSERT_EQ(els.size(), 2u);
  EXPECT_EQ(els[1].pointer(), "/elements/1");
  EXPECT_NO_THROW(n.done());
}

TEST(Config, UnknownKeyIsNamed) {
  Node n = parse(R"({"pitch_mm": 15, "pitch": 15})", "e.json");
  n.number("pitch_mm");
  auto e = capture([&] { n.done(); });
  EXPECT_EQ(e.file(), "e.json");
  EXPECT_EQ(e.pointer(), "/pitch");
  EXPECT_NE(e.problem().find("unknown key"), std::string::npos);
}

TEST(Config, AMisspeltRequiredKeyIsNamedWithTheKeyItMeant) {
  Node n = parse(R"({"pich_mm": 15})", "e.json");
  auto e = capture([&] { n.number("pitch_mm", Range::positive()); });
  EXPECT_EQ(e.pointer(), "/pich_mm");
  EXPECT_NE(e.problem().find("unknown key; did you mean \"pitch_mm\""), std::string::npos) << e.problem();
}

TEST(Config, AnUnknownKeyIsOfferedTheNearestAbsentKeyAskedFor) {
  Node n = parse(R"({"lenght_mm": 15})", "e.json");
  n.number_or("length_mm", 1.0);
  n.number_or("width_mm", 1.0);
  auto e = capture([&] { n.done(); });
  EXPECT_EQ(e.pointer(), "/lenght_mm");
  EXPECT_NE(e.problem().find("did you mean \"length_mm\"?"), std::string::npos) << e.problem();
  Node swapped = parse(R"({"hnad": "left"})", "e.json");
  swapped.choice_or("hand", "right", {"right", "left"});
  EXPECT_NE(capture([&] { swapped.done(); }).problem().find("did you mean \"hand\"?"), std::string::npos);
  // A two-character key is one edit from its valid neighbours: a missing A1 beside A2 is missing, A2 is no typo.
  Node coefficients = parse(R"({"A2": 1})", "e.json");
  EXPECT_EQ(capture([&] { coefficients.number("A1"); }).pointer(), "/A1");
  Node far = parse(R"({"colour": 1})", "e.json");
  far.number_or("length_mm", 1.0);
  EXPECT_EQ(capture([&] { far.done(); }).problem(), "unknown key (misspelt, or not valid here)");
}

TEST(Config, ANumberBeyondADoubleIsNamedByItsPointer) {
  for (const auto& [text, pointer] : {std::pair{R"({"a": {"b": [1, 2, 1e400]}})", "/a/b/2"},
                                      {R"({"a": [{"x": 1}, {"y": -1e999}]})", "/a/1/y"},
                                      {R"({"p~q/r": 1e309})", "/p~0q~1r"}}) {
    auto e = capture([&] { parse(text, "big.json"); });
    EXPECT_EQ(e.file(), "big.json");
    EXPECT_EQ(e.pointer(), pointer) << text;
    EXPECT_NE(e.problem().find("beyond the range of a double"), std::string::npos) << e.problem();
  }
}

TEST(Config, MissingKeyIsNamed) {
  Node n = parse(R"({"nested": {}})", "m.json");
  auto e = capture([&] { n.object("nested").number("gap_mm", Range::positive()); });
  EXPECT_EQ(e.pointer(), "/nested/gap_mm");
  EXPECT_NE(e.problem().find("missing"), std::string::npos);
  EXPECT_NE(e.problem().find("> 0"), std::string::npos);
}

TEST(Config, WrongTypeIsNamed) {
  Node n = parse(R"({"pitch_mm": "fifteen", "flights": 2.5})", "t.json");
  auto e = capture([&] { n.number("pitch_mm"); });
  EXPECT_EQ(e.pointer(), "/pitch_mm");
  EXPECT_NE(e.problem().find("found a string"), std::string::npos);
  auto e2 = capture([&] { n.integer("flights", 1, 3); });
  EXPECT_NE(e2.problem().find("an integer"), std::string::npos);
}

TEST(Config, OutOfRangeNamesArrayIndex) {
  Node n = parse(kDoc, "r.json");
  auto els = n.objects("elements");
  auto e = capture([&] { els[1].number("length_mm", Range::positive()); });
  EXPECT_EQ(e.pointer(), "/elements/1/length_mm");
  EXPECT_NE(e.problem().find("found -1"), std::string::npos);
}

TEST(Config, BadChoiceListsAllowed) {
  Node n = parse(R"({"hand": "up"})", "h.json");
  auto e = capture([&] { n.choice("hand", {"right", "left"}); });
  EXPECT_NE(e.problem().find("\"right\", \"left\""), std::string::npos);
  EXPECT_NE(e.problem().find("\"up\""), std::string::npos);
}

TEST(Config, SyntaxErrorGivesLine) {
  auto e = capture([] { parse("{\n  \"a\": 1,\n  \"b\": }\n", "s.json"); });
  EXPECT_EQ(e.file(), "s.json");
  EXPECT_NE(e.problem().find("line 3"), std::string::npos);
}

TEST(Config, MissingFileIsConfigError) {
  auto e = capture([] { tsesim::config::load("/nonexistent/dir/x.json"); });
  EXPECT_EQ(e.file(), "/nonexistent/dir/x.json");
}

TEST(Config, RangeDescriptions) {
  EXPECT_EQ(Range::positive().describe(), "a finite number > 0");
  EXPECT_EQ(Range::closed(0, 1).describe(), "a finite number in [0, 1]");
  EXPECT_FALSE(Range::positive().contains(0.0));
  EXPECT_FALSE(Range::any().contains(std::numeric_limits<double>::quiet_NaN()));
}
