// The campaign's point runner with checkpoints: writing them (here at every step) changes nothing the run
// reports, and a finished run leaves no checkpoint folder behind.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "calib/element_point_runner.hpp"

namespace tsesim::calib {
namespace {

namespace fs = std::filesystem;

ElementPointRunner wide_c15_runner(PointCheckpoints checkpoints) {
  ElementRunSetup e{"wide/C15",
                    geometry::ElementGeometry::load(std::string(TSESIM_SOURCE_DIR) + "/tests/sph/data/wide_C15.json"),
                    {}};
  e.options.dx = 0.5e-3;
  e.options.packing_steps = 100;
  sph::ElementRunControl c;
  c.max_revolutions = 0.0008;  // about 40 steps
  return ElementPointRunner({e}, c, std::move(checkpoints));
}

TEST(ElementPointRunner, CheckpointsChangeNothingAndAFinishedRunLeavesNone) {
  const fs::path root = fs::temp_directory_path() / "tsesim_test_point_checkpoints";
  fs::remove_all(root);
  auto plain = wide_c15_runner({});
  auto checkpointed = wide_c15_runner({root, 0.0});
  const auto a = plain.run(0, 50.0, false), b = checkpointed.run(0, 50.0, false);
  ASSERT_GT(a.at("steps").get<long>(), 10);
  for (const char* key : {"steps", "revolutions", "V_star", "P_star", "dp_star", "max_density_deviation"})
    EXPECT_EQ(a.at(key), b.at(key)) << key;
  EXPECT_FALSE(b.contains("resumed_from_checkpoint"));
  EXPECT_TRUE(!fs::exists(root) || fs::is_empty(root)) << "a finished run's checkpoint folder is removed";
  fs::remove_all(root);
}

}  // namespace
}  // namespace tsesim::calib
