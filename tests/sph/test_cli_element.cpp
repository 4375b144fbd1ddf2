// `tsesim element` on input that cannot make a scene: exit code 2, a message naming the quantity, nothing written.
#include <gtest/gtest.h>

#include <filesystem>

#include "support/run_tsesim.hpp"

namespace fs = std::filesystem;
using tsesim::testing::run_tsesim;

TEST(CliElement, CellThatIsNotAWholeNumberOfPeriodsIsRejected) {
  const fs::path out = fs::temp_directory_path() / "tsesim_element_bad_cell";
  fs::remove_all(out);
  // C15's period is T/3 = 5 mm; 7 mm would not match itself across the periodic seam.
  const auto r = run_tsesim("element nano16/C15 --cell-length-mm 7 --dx-mm 0.5 -o " + out.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("not a whole number of the element's period 5 mm"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(CliElement, UnknownElementIsRejected) {
  const fs::path out = fs::temp_directory_path() / "tsesim_element_unknown";
  fs::remove_all(out);
  const auto r = run_tsesim("element nano16/C99 -o " + out.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("nano16/C99"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}
