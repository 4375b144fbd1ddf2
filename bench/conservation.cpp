// Long-run conservation benchmark (bench/run_benchmarks): runs a scene file for its whole duration and checks
// what a long run can lose without the stability guard noticing. Every output interval it samples the
// particles that left the fluid (inside a wall, or outside the box on a closed axis), non-finite states, the
// mean density drift mean(rho)/rho0 - 1 and max |rho/rho0 - 1|; each wall's torque is averaged over the last
// tenth of the run. Mass is n m with a fixed particle mass m, so it is conserved exactly when no particle is
// lost; the density drift is the part that can creep.
// Usage: bench_conservation SCENE.json SERIES.csv   (prints a JSON summary, with the diagnosis and exit 3 when
// the guard stopped the run)
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "common/errors.hpp"
#include "common/output.hpp"
#include "sph/scene/scene.hpp"

namespace {

using namespace tsesim;
using namespace tsesim::sph;

struct Sample {
  long outside = 0, nonfinite = 0;
  double mean_drift = 0.0, max_deviation = 0.0;
};

// The worst of every sample so far, and the last one.
struct Worst {
  Sample worst, last;
  void add(const Sample& s) {
    worst.outside = std::max(worst.outside, s.outside);
    worst.nonfinite = std::max(worst.nonfinite, s.nonfinite);
    if (std::abs(s.mean_drift) > std::abs(worst.mean_drift)) worst.mean_drift = s.mean_drift;
    worst.max_deviation = std::max(worst.max_deviation, s.max_deviation);
    last = s;
  }
};

Sample sample(const Simulation& sim) {
  const auto& s = sim.setup();
  const auto& p = sim.particles();
  Sample r;
  double rho_sum = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3 x(p.x[i], p.y[i], p.z[i]);
    if (!std::isfinite(x.sum() + p.rho[i] + p.vx[i] + p.vy[i] + p.vz[i])) {
      ++r.nonfinite;
      continue;
    }
    bool out = false;
    for (int a = 0; a < 3; ++a) out |= !s.box.periodic[a] && (x[a] < s.box.lo[a] || x[a] > s.box.hi[a]);
    for (const auto& w : s.walls) out |= w->sample(x, sim.time()).distance < 0.0;
    r.outside += out;
    rho_sum += p.rho[i];
    r.max_deviation = std::max(r.max_deviation, std::abs(p.rho[i] / s.fluid.density - 1.0));
  }
  const double counted = static_cast<double>(p.size() - static_cast<std::size_t>(r.nonfinite));
  r.mean_drift = counted > 0 ? rho_sum / counted / s.fluid.density - 1.0 : std::nan("");
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: bench_conservation SCENE.json SERIES.csv\n");
    return kExitInputError;
  }
  nlohmann::json summary;
  std::string csv = "t_s,step,outside_fluid,nonfinite,mean_density_drift,max_density_deviation,kinetic_energy_J\n";
  int code = 0;
  try {
    const Scene scene = load_scene(argv[1]);
    Simulation sim(scene.setup);
    const long total = static_cast<long>(std::ceil(scene.duration / sim.dt() - 1e-9));
    const long every = std::max(1L, std::lround(scene.output.interval / sim.dt()));
    const long average_from = total - total / 10;
    const std::size_t walls = scene.setup.walls.size();
    std::vector<double> torque(walls, 0.0);
    long averaged = 0;
    Worst seen;
    const auto record = [&] {
      const Sample s = sample(sim);
      seen.add(s);
      csv += fmt::format("{:.9g},{},{},{},{:.6e},{:.6e},{:.6e}\n", sim.time(), sim.steps(), s.outside, s.nonfinite,
                         s.mean_drift, s.max_deviation, sim.kinetic_energy());
    };
    record();
    const auto t0 = std::chrono::steady_clock::now();
    try {
      while (sim.steps() < total) {
        sim.step();
        if (sim.steps() >= average_from) {
          for (std::size_t w = 0; w < walls; ++w) torque[w] += sim.wall_torque(w);
          ++averaged;
        }
        if (sim.steps() % every == 0 || sim.steps() == total) record();
      }
      nlohmann::json wall_torques = nlohmann::json::object();
      for (std::size_t w = 0; w < walls; ++w)
        wall_torques[scene.setup.walls[w]->name()] = torque[w] / static_cast<double>(averaged);
      summary["torque_last_tenth_Nm"] = wall_torques;
    } catch (const UnstableRunError& e) {
      // The samples up to the stop stay in the series: they show how the run got there.
      record();
      summary["guard"] = e.what();
      code = kExitUnstable;
    }
    summary["wall_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const Vec3 v = sim.mean_velocity();
    summary["mean_velocity_m_s"] = {v.x(), v.y(), v.z()};
    summary["particles"] = sim.particles().size();
    summary["steps"] = sim.steps();
    summary["t_end_s"] = sim.time();
    summary["max_outside_fluid"] = seen.worst.outside;
    summary["max_nonfinite"] = seen.worst.nonfinite;
    summary["worst_mean_density_drift"] = seen.worst.mean_drift;
    summary["final_mean_density_drift"] = seen.last.mean_drift;
    summary["max_density_deviation"] = seen.worst.max_deviation;
    write_file_atomic(argv[2], csv);
  } catch (const InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitInputError;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  std::cout << summary.dump() << "\n";
  return code;
}
