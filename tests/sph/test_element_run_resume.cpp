// An element run killed mid-run and resumed from its last checkpoint (element_run_checkpoint.hpp) gives what the
// uninterrupted run gives, bit for bit: its series, its tracers' segregation and snapshots, its steps. The kill
// falls after the tracers are set, so the tracer labels, the segregation clock and a taken snapshot cross it.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "common/checksum.hpp"
#include "common/errors.hpp"
#include "sph/scene/element_run.hpp"
#include "sph/scene/element_run_checkpoint.hpp"
#include "sph/scene/element_scene.hpp"
#include "support/wide_element.hpp"

namespace tsesim::sph {
namespace {

namespace fs = std::filesystem;

using tsesim::testing::wide_c15;

// A mixing run of the wide C15 over its whole length, short enough for a test: tracers set at 0.002 rev (about
// 100 steps), segregation sampled every 0.00025 rev, snapshots at N = 0 and 0.0015.
struct Case {
  ElementRunOptions o;
  ElementRunControl c;
  ElementScene scene;
  Case() : o(options()), c(control()), scene(make_element_scene(wide_c15(), o)) {}
  static ElementRunOptions options() {
    ElementRunOptions o;
    o.dx = 0.5e-3;
    o.packing_steps = 100;
    o.cell_length = wide_c15().derived().length;
    return o;
  }
  static ElementRunControl control() {
    ElementRunControl c;
    c.mixing = true;
    c.tracer_start_revolutions = 0.001;
    c.mixing_revolutions = 0.002;
    c.box_m = 1.5e-3;
    c.segregation_samples_per_revolution = 4000;
    c.snapshot_revolutions = {0.0, 0.0015};
    return c;
  }
};

TEST(ElementRunResume, AKilledAndResumedRunEqualsTheUninterruptedOneBitForBit) {
  Case k;
  Simulation whole_sim(k.scene.setup);
  const ElementRunResult whole = run_element(whole_sim, k.scene, wide_c15(), k.o, k.c);
  ASSERT_GE(whole.mixing.N.size(), 5u);
  ASSERT_EQ(whole.mixing.snapshots.size(), 2u);
  const long kill_step = whole.steps * 2 / 3;
  ASSERT_GT(kill_step * whole_sim.dt(), whole.mixing.tracer_time) << "the kill must fall after the tracers are set";

  const fs::path dir = fs::temp_directory_path() / "tsesim_test_element_resume";
  fs::remove_all(dir);
  // A checkpoint before every step, and a kill (an exception out of the observer) after step `kill_step`.
  struct Killed {};
  Simulation first_sim(k.scene.setup);
  const auto kill_at = [&](const Simulation& s) {
    if (s.steps() == kill_step) throw Killed{};
  };
  EXPECT_THROW(run_element(first_sim, k.scene, wide_c15(), k.o, k.c, kill_at, {dir, 0.0}), Killed);
  ASSERT_TRUE(fs::exists(dir / kElementRunProgressFile));

  Simulation resumed_sim(k.scene.setup);
  const ElementRunResult resumed = run_element(resumed_sim, k.scene, wide_c15(), k.o, k.c, {}, {dir, 1e9});
  EXPECT_TRUE(resumed.resumed);
  EXPECT_FALSE(whole.resumed);
  EXPECT_EQ(resumed.steps, whole.steps);
  EXPECT_EQ(resumed.stop_reason, whole.stop_reason);
  EXPECT_EQ(resumed.t, whole.t);
  EXPECT_EQ(resumed.v_star, whole.v_star);
  EXPECT_EQ(resumed.p_star, whole.p_star);
  EXPECT_EQ(resumed.p_star_viscous, whole.p_star_viscous);
  EXPECT_EQ(resumed.max_density_deviation, whole.max_density_deviation);
  EXPECT_EQ(resumed.mixing.tracer_time, whole.mixing.tracer_time);
  EXPECT_EQ(resumed.mixing.N, whole.mixing.N);
  for (int kind = 0; kind < 3; ++kind) {
    EXPECT_EQ(resumed.mixing.S[kind], whole.mixing.S[kind]) << kind;
    EXPECT_EQ(resumed.mixing.last[kind].S_random, whole.mixing.last[kind].S_random) << kind;
    EXPECT_EQ(resumed.mixing.fits[kind].segments.size(), whole.mixing.fits[kind].segments.size()) << kind;
  }
  ASSERT_EQ(resumed.mixing.snapshots.size(), whole.mixing.snapshots.size());
  for (std::size_t s = 0; s < whole.mixing.snapshots.size(); ++s) {
    EXPECT_EQ(resumed.mixing.snapshots[s].N, whole.mixing.snapshots[s].N);
    EXPECT_EQ(resumed.mixing.snapshots[s].x, whole.mixing.snapshots[s].x);
    EXPECT_EQ(resumed.mixing.snapshots[s].code, whole.mixing.snapshots[s].code);
  }
  EXPECT_EQ(resumed_sim.particles().x, whole_sim.particles().x);
  EXPECT_EQ(resumed_sim.particles().vz, whole_sim.particles().vz);
  EXPECT_EQ(resumed_sim.labels(), whole_sim.labels());
  fs::remove_all(dir);
}

// A warm-started characteristic run (element_run.hpp's WarmStart) keeps its own clock across a resume: its start
// time and start-up minimum travel in the progress file, and the resumed run need not have the source's flow.
TEST(ElementRunResume, AWarmStartedRunResumesWithItsOwnClock) {
  Case k;
  k.c.mixing = false;
  k.c.max_revolutions = 0.002;
  Simulation source(k.scene.setup);
  run_element(source, k.scene, wide_c15(), k.o, k.c);
  const WarmStart warm{0.0, 3.0};
  ElementRunOptions o = k.o;
  o.fz = 80.0;
  ElementScene scene = make_element_scene(wide_c15(), o);
  Simulation whole_sim(scene.setup);
  whole_sim.continue_flow_of(source);
  const ElementRunResult whole = run_element(whole_sim, scene, wide_c15(), o, k.c, {}, {}, warm);
  ASSERT_GT(whole.start_time, 0.0);
  ASSERT_GT(whole.steps, 30);

  const fs::path dir = fs::temp_directory_path() / "tsesim_test_element_resume_warm";
  fs::remove_all(dir);
  struct Killed {};
  Simulation first_sim(scene.setup);
  first_sim.continue_flow_of(source);
  const long kill_step = whole.steps / 2;
  const auto kill_at = [&](const Simulation& s) {
    if (s.steps() == kill_step) throw Killed{};
  };
  EXPECT_THROW(run_element(first_sim, scene, wide_c15(), o, k.c, kill_at, {dir, 0.0}, warm), Killed);
  Simulation resumed_sim(scene.setup);  // from rest: the checkpoint holds the flow
  const ElementRunResult resumed = run_element(resumed_sim, scene, wide_c15(), o, k.c, {}, {dir, 1e9});
  EXPECT_TRUE(resumed.resumed);
  ASSERT_TRUE(resumed.warm_start.has_value());
  EXPECT_EQ(resumed.warm_start->min_relaxation_times, 3.0);
  EXPECT_EQ(resumed.start_time, whole.start_time);
  EXPECT_EQ(resumed.steps, whole.steps);
  EXPECT_EQ(resumed.revolutions, whole.revolutions);
  EXPECT_EQ(resumed.t, whole.t);
  EXPECT_EQ(resumed.v_star, whole.v_star);
  EXPECT_EQ(resumed_sim.particles().x, whole_sim.particles().x);
  fs::remove_all(dir);
}

std::string contents(const fs::path& f) {
  std::ifstream is(f, std::ios::binary);
  return {std::istreambuf_iterator<char>(is), {}};
}

// The files of `dir` whose names start with `stem` and go on with ".corrupt-".
std::vector<fs::path> moved_aside(const fs::path& dir, const std::string& stem) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().rfind(stem + ".corrupt-", 0) == 0) out.push_back(e.path());
  return out;
}

// A damaged checkpoint, of the solver or of the run's progress, is found by its CRC-32 (or its broken text), moved
// aside, and not resumed from: the run starts afresh, its simulation untouched, and gives the uninterrupted result.
TEST(ElementRunResume, ADamagedCheckpointIsMovedAsideAndTheRunStartsAfresh) {
  Case k;
  k.c.mixing = false;
  k.c.max_revolutions = 0.002;
  Simulation whole_sim(k.scene.setup);
  const ElementRunResult whole = run_element(whole_sim, k.scene, wide_c15(), k.o, k.c);
  const fs::path dir = fs::temp_directory_path() / ("tsesim_test_element_resume_damaged_" + std::to_string(::getpid()));
  struct Killed {};
  const long kill_step = whole.steps / 2;
  const auto kill_at = [&](const Simulation& s) {
    if (s.steps() == kill_step) throw Killed{};
  };
  struct Damage {
    std::string what;
    bool solver;  // the solver's file, else the progress file
    std::function<void(std::string&)> apply;
  };
  const std::vector<Damage> damages{
      {"a bit of a particle's position flipped", true, [](std::string& d) { d[d.size() / 2] ^= 0x10; }},
      {"the solver file truncated", true, [](std::string& d) { d.resize(d.size() - 100); }},
      {"the solver file cut to its header", true, [](std::string& d) { d.resize(12); }},
      {"a digit of the progress' V* series changed", false,
       [](std::string& d) { d[d.find_first_of("2468", d.find("\"v_star\":"))] ^= 0x01; }},
      {"the progress file truncated", false, [](std::string& d) { d.resize(d.size() / 2); }},
  };
  for (const auto& damage : damages) {
    SCOPED_TRACE(damage.what);
    fs::remove_all(dir);
    Simulation first_sim(k.scene.setup);
    EXPECT_THROW(run_element(first_sim, k.scene, wide_c15(), k.o, k.c, kill_at, {dir, 0.0}), Killed);
    const auto progress = nlohmann::json::parse(contents(dir / kElementRunProgressFile));
    const fs::path file = damage.solver ? dir / progress.at("solver_file").get<std::string>() : dir / kElementRunProgressFile;
    std::string data = contents(file);
    damage.apply(data);
    std::ofstream(file, std::ios::binary | std::ios::trunc) << data;

    Simulation fresh(k.scene.setup);
    const auto x0 = fresh.particles().x;
    EXPECT_FALSE(load_element_run(dir, fresh).has_value());
    EXPECT_EQ(fresh.steps(), 0);
    EXPECT_EQ(fresh.particles().x, x0) << "a damaged checkpoint changed the simulation";
    const auto aside = moved_aside(dir, file.filename().string());
    ASSERT_EQ(aside.size(), 1u) << "the damaged file is kept under another name";
    EXPECT_EQ(contents(aside[0]), data);
    EXPECT_FALSE(fs::exists(dir / kElementRunProgressFile)) << "the damaged checkpoint is still there to resume from";

    Simulation rerun_sim(k.scene.setup);
    const ElementRunResult rerun = run_element(rerun_sim, k.scene, wide_c15(), k.o, k.c, {}, {dir, 1e9});
    EXPECT_FALSE(rerun.resumed);
    EXPECT_EQ(rerun.v_star, whole.v_star);
    EXPECT_EQ(rerun_sim.particles().x, whole_sim.particles().x);
  }
  fs::remove_all(dir);
}

TEST(ElementRunResume, ASolverCheckpointWithAFlippedBitIsRefusedNamingTheFile) {
  Case k;
  const fs::path file = fs::temp_directory_path() / ("tsesim_test_checkpoint_flipped_" + std::to_string(::getpid()) + ".bin");
  Simulation a(k.scene.setup);
  a.step();
  a.save_checkpoint(file);
  std::string data = contents(file);
  for (std::size_t at : {std::size_t{9}, data.size() / 3, data.size() - 1}) {
    std::string bad = data;
    bad[at] ^= 0x01;
    std::ofstream(file, std::ios::binary | std::ios::trunc) << bad;
    Simulation b(k.scene.setup);
    try {
      b.load_checkpoint(file);
      FAIL() << "resumed from a checkpoint with byte " << at << " altered";
    } catch (const CorruptFileError& e) {
      EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("CRC-32"), std::string::npos) << e.what();
      EXPECT_EQ(e.file(), file);
    }
    EXPECT_EQ(b.steps(), 0);
  }
  fs::remove(file);
}

TEST(ElementRunResume, AProgressFileOfAnotherKindIsAnInputErrorNamingIt) {
  Case k;
  const fs::path dir = fs::temp_directory_path() / "tsesim_test_element_resume_bad";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / kElementRunProgressFile) << R"({"schema": "something-else"})";
  Simulation sim(k.scene.setup);
  try {
    load_element_run(dir, sim);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(kElementRunProgressFile), std::string::npos) << e.what();
  }
  EXPECT_FALSE(load_element_run(fs::temp_directory_path() / "tsesim_no_such_checkpoint", sim).has_value());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tsesim::sph
