// The warnings a finished scene run gives about its own answer, on the stability map's plane drag channel.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "sph/scene/scene.hpp"
#include "sph/scene/scene_checks.hpp"
#include "support/temp_dir.hpp"

namespace tsesim::sph {
namespace {

// The shipped stress scene with its gap set to `gap_mm` (0.8 mm = 8 dx as shipped), no body force.
sph::Setup drag_channel(double gap_mm = 0.8) {
  const std::filesystem::path shipped = std::string(TSESIM_SOURCE_DIR) + "/configs/scenes/drag_channel_stress.json";
  nlohmann::json j = nlohmann::json::parse(std::ifstream(shipped));
  j["box"]["hi_mm"][1] = gap_mm;
  j["walls"][1]["point_mm"][1] = gap_mm;
  const tsesim::testing::TempDir tmp;
  const auto file = tmp.path() / "drag_channel.json";
  std::ofstream(file) << j.dump();
  return load_scene(file).setup;
}

bool mentions(const std::vector<std::string>& warnings, const std::string& what) {
  for (const auto& w : warnings)
    if (w.find(what) != std::string::npos) return true;
  return false;
}

TEST(SceneChecks, TheNarrowestGapBetweenTwoPlanesIsTheirDistance) {
  const Simulation sim(drag_channel());
  EXPECT_NEAR(narrowest_gap(sim), 0.8e-3, 1e-12);
}

TEST(SceneChecks, APressureDrivenFlowInAGapUnderEightSpacingsIsWarnedAbout) {
  const std::vector<Vec3> steady{Vec3(0, 0, 0.005), Vec3(0, 0, 0.005)};
  sph::Setup resolved = drag_channel();
  resolved.body_force = Vec3(0, 0, -30.0);
  EXPECT_TRUE(scene_warnings(Simulation(resolved), steady).empty());  // 8 spacings: resolved
  sph::Setup narrow = drag_channel(0.4);  // 4 spacings
  narrow.body_force = resolved.body_force;
  const Simulation coarse(narrow);
  EXPECT_TRUE(mentions(scene_warnings(coarse, steady), "4 particle spacings")) << scene_warnings(coarse, steady).size();
  // A drag flow alone is exact on any gap (linear profile): no warning.
  narrow.body_force = Vec3::Zero();
  EXPECT_TRUE(scene_warnings(Simulation(narrow), steady).empty());
}

TEST(SceneChecks, AMeanVelocityThatStillMovesAtTheEndIsWarnedAbout) {
  const Simulation sim(drag_channel());
  // 2 % of its size over the tail: warned; 0.5 %: steady.
  EXPECT_TRUE(mentions(scene_warnings(sim, {Vec3(0, 0, 0.0049), Vec3(0, 0, 0.0050)}), "still moved by 2 %"));
  EXPECT_TRUE(scene_warnings(sim, {Vec3(0, 0, 0.004975), Vec3(0, 0, 0.0050), Vec3(0, 0, 0.00499)}).empty());
}

}  // namespace
}  // namespace tsesim::sph
