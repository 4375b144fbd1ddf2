#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "common/output.hpp"
#include "common/progress.hpp"

namespace fs = std::filesystem;

TEST(Output, AtomicWriteLeavesNoTemporary) {
  const fs::path dir = fs::temp_directory_path() / "tsesim_test_output";
  fs::remove_all(dir);
  tsesim::RunFolder f(dir, "test", {"tsesim", "test"});
  f.write_text("a.csv", "x,y\n1,2\n");
  f.finish({{"answer", 42}});
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    ++n;
    EXPECT_NE(e.path().filename().string().front(), '.') << "temporary left: " << e.path();
  }
  EXPECT_EQ(n, 2u);
  std::ifstream in(dir / "run.json");
  auto m = nlohmann::json::parse(in);
  EXPECT_EQ(m["inputs"]["answer"], 42);
  EXPECT_EQ(m["files"][0], "a.csv");
  EXPECT_TRUE(m.contains("git_revision"));
  EXPECT_GE(m["threads"].get<int>(), 1);
  EXPECT_EQ(m["mpi_ranks"], 1);
  fs::remove_all(dir);
}

TEST(Progress, FormatsDurations) {
  EXPECT_EQ(tsesim::Progress::format_duration(59.4), "0:59");
  EXPECT_EQ(tsesim::Progress::format_duration(3725), "1:02:05");
  EXPECT_EQ(tsesim::Progress::format_duration(-1), "--:--");
}
