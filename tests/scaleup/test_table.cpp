// The text table behind proposals.csv/.md and equivalents.csv/.md: quoting, escaping, alignment.
#include <gtest/gtest.h>

#include "onedmodel/scaleup_table.hpp"

namespace tsesim::oned {
namespace {

TextTable sample() { return {{"quantity", "unit", "value"}, {{"rule met to |ln(x)|", "-", "1e-9"}, {"a, b", "σ", "\"q\""}}}; }

TEST(TextTable, CsvQuotesCellsWithCommasAndQuotes) {
  EXPECT_EQ(sample().csv(), "quantity,unit,value\nrule met to |ln(x)|,-,1e-9\n\"a, b\",σ,\"\"\"q\"\"\"\n");
}

TEST(TextTable, MarkdownEscapesPipes) {
  EXPECT_EQ(sample().markdown(),
            "| quantity | unit | value |\n| --- | --- | --- |\n| rule met to \\|ln(x)\\| | - | 1e-9 |\n| a, b | σ | \"q\" |\n");
}

TEST(TextTable, TerminalAlignsByCharactersNotBytes) {
  EXPECT_EQ(sample().terminal(),
            "quantity             unit  value\n"
            "rule met to |ln(x)|  -     1e-9\n"
            "a, b                 σ     \"q\"\n");
}

}  // namespace
}  // namespace tsesim::oned
