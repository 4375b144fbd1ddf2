// Checkpoint/resume reproduces an uninterrupted run bit for bit; the stability guard stops a run that
// leaves its limits with a diagnosis.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "common/errors.hpp"
#include "sph/geometry/simple_walls.hpp"
#include "sph/scene/lattice.hpp"
#include "sph/solver/simulation.hpp"

namespace tsesim::sph {
namespace {

namespace fs = std::filesystem;
using geometry::PlaneWall;

// A Poiseuille channel 12 dx wide, started from rest under a body force.
Setup channel(double sound_speed = 1.0) {
  Setup s;
  s.fluid.viscosity = 0.1;
  s.fluid.sound_speed = sound_speed;
  s.numerics.dx = 1e-4;
  const double W = 12e-4;
  s.box.hi = {8e-4, W, 8e-4};
  s.box.periodic = {true, false, true};
  s.walls = {std::make_shared<PlaneWall>("bottom", Vec3(0, 0, 0), Vec3(0, 1, 0)),
             std::make_shared<PlaneWall>("top", Vec3(0, W, 0), Vec3(0, -1, 0), Vec3(0.005, 0, 0))};
  s.body_force = {5.0, 0, 0};
  s.particles = fill_lattice(s.box, s.numerics.dx, fluid_side_of(s.walls));
  return s;
}

void expect_same_state(const Simulation& a, const Simulation& b) {
  ASSERT_EQ(a.particles().size(), b.particles().size());
  EXPECT_EQ(a.time(), b.time());
  EXPECT_EQ(a.steps(), b.steps());
  const auto& p = a.particles();
  const auto& q = b.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    ASSERT_EQ(p.x[i], q.x[i]) << i;
    ASSERT_EQ(p.y[i], q.y[i]) << i;
    ASSERT_EQ(p.vx[i], q.vx[i]) << i;
    ASSERT_EQ(p.vy[i], q.vy[i]) << i;
    ASSERT_EQ(p.rho[i], q.rho[i]) << i;
  }
  EXPECT_EQ(a.wall_force(1).x(), b.wall_force(1).x());
  EXPECT_EQ(a.wall_torque(1), b.wall_torque(1));
}

TEST(Checkpoint, ResumeEqualsUninterruptedRun) {
  const fs::path file = fs::temp_directory_path() / "tsesim_test_checkpoint.bin";
  Simulation whole(channel());
  for (int k = 0; k < 200; ++k) whole.step();

  Simulation first(channel());
  for (int k = 0; k < 90; ++k) first.step();
  first.save_checkpoint(file);
  Simulation resumed(channel());
  resumed.load_checkpoint(file);
  for (int k = 90; k < 200; ++k) resumed.step();
  fs::remove(file);
  expect_same_state(whole, resumed);
  EXPECT_GT(whole.mean_velocity().x(), 0.0);
}

TEST(Checkpoint, RejectsADifferentScene) {
  const fs::path file = fs::temp_directory_path() / "tsesim_test_checkpoint_other.bin";
  Simulation a(channel(1.0));
  a.save_checkpoint(file);
  Simulation b(channel(2.0));
  EXPECT_THROW(b.load_checkpoint(file), InputError);
  fs::remove(file);
}

std::string guard_message(Setup s, int steps) {
  Simulation sim(std::move(s));
  try {
    for (int k = 0; k < steps; ++k) sim.step();
  } catch (const UnstableRunError& e) {
    return e.what();
  }
  return "";
}

TEST(Guard, TooLowSoundSpeedStopsWithTheSafeSpeed) {
  // A closed box under a strong body force: the hydrostatic density variation rho f H / (rho c^2) is
  // 10 x 1.2e-3 / 0.1^2 = 1.2, far above the 10 % limit.
  auto s = channel(0.1);
  s.walls.pop_back();
  s.walls.push_back(std::make_shared<PlaneWall>("top", Vec3(0, 12e-4, 0), Vec3(0, -1, 0)));
  s.body_force = {0, -10.0, 0};
  const std::string msg = guard_message(std::move(s), 5000);
  EXPECT_NE(msg.find("density deviation"), std::string::npos) << msg;
  EXPECT_NE(msg.find("speed of sound of at least"), std::string::npos) << msg;
  EXPECT_NE(msg.find("at t ="), std::string::npos) << msg;
}

TEST(Guard, NonFiniteStateIsCaught) {
  auto s = channel();
  s.particles.x[3] = std::nan("");
  s.guard.check_interval = 1;
  const std::string msg = guard_message(std::move(s), 3);
  EXPECT_NE(msg.find("NaN"), std::string::npos) << msg;
}

TEST(Guard, ParticleInsideASolidIsCaught) {
  auto s = channel();
  // Deep inside the bottom plate and moving further in: the bounded repulsion cannot bring it back at once.
  s.particles.y[0] = -5e-4;
  s.particles.vy.assign(s.particles.size(), 0.0);
  s.particles.vy[0] = -0.3;
  const std::string msg = guard_message(std::move(s), 3);
  EXPECT_NE(msg.find("inside the solid of wall bottom"), std::string::npos) << msg;
}

TEST(SimulationSetup, RejectsATimeStepAboveTheLimits) {
  auto s = channel();
  s.numerics.fixed_dt = 1.0;
  EXPECT_THROW(Simulation sim(std::move(s)), InputError);
}

TEST(SimulationSetup, RejectsAPeriodicAxisShorterThanTwoAndAHalfSupports) {
  auto s = channel();
  s.box.hi.z() = 5e-4;  // 2.08 supports of 2h = 2.4e-4 m
  s.particles = fill_lattice(s.box, s.numerics.dx, fluid_side_of(s.walls));
  EXPECT_THROW(Simulation sim(std::move(s)), InputError);
}

TEST(Lattice, SlabLabelsSplitTheChannelEvenly) {
  auto s = channel();
  label_slabs(s.particles, s.box, 0, 2);
  long zeros = 0;
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    EXPECT_EQ(s.particles.label[i], s.particles.x[i] < 4e-4 ? 0 : 1);
    zeros += s.particles.label[i] == 0;
  }
  EXPECT_EQ(2 * zeros, static_cast<long>(s.particles.size()));
  // A plane lattice puts every particle dx/2 or more from the walls; 12 rows across 12 dx.
  EXPECT_EQ(s.particles.size(), 8u * 12u * 8u);
}

}  // namespace
}  // namespace tsesim::sph
