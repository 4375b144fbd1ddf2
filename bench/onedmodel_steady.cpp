// Benchmark: a 40-element NANO16 screw (test library) from empty to steady state. Target: < 0.2 s.
// Usage: bench_onedmodel_steady [library.json] [repeats]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "onedmodel/process_simulation.hpp"

int main(int argc, char** argv) {
  using namespace tsesim::oned;
  const std::string lib_path =
      argc > 1 ? argv[1] : std::string(TSESIM_SOURCE_DIR) + "/tests/onedmodel/data/test_library.json";
  const int repeats = argc > 2 ? std::max(1, std::stoi(argv[2])) : 5;
  const ElementLibrary lib = load_library(lib_path);
  // Feed and melt conveying, a kneading block, a mixing zone closed by a left-handed element, degassing,
  // a second kneading block and the discharge zone: 40 elements.
  std::vector<std::string> names;
  const auto add = [&](const char* name, int count) { names.insert(names.end(), count, name); };
  add("C20", 8);
  add("C15", 3);
  add("K30", 3);
  add("K60", 2);
  add("C20", 4);
  add("C15", 2);
  add("K30", 2);
  add("C15-LH", 1);
  add("C20", 5);
  add("C15", 2);
  add("K60", 2);
  add("C20", 2);
  add("C15", 2);
  add("C10", 2);
  const Numerics numerics;
  const Screw screw = build_screw(names, lib, numerics.cell_length_m);
  const Material material{1100.0, std::make_shared<NewtonianViscosity>(1000.0)};
  Die die;
  die.type = "capillary";
  die.K_per_m3 = capillary_K(2e-3, 5e-3);
  const std::vector<Phase> phases{{{1.0 / 3600.0, 150.0 / 60.0}}};

  double best = 1e300;
  SimulationResult res;
  for (int r = 0; r < repeats; ++r) {
    ProcessSimulation sim(screw, material, die, numerics);
    const auto t0 = std::chrono::steady_clock::now();
    res = sim.run(phases);
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  const auto& last = res.series.back();
  std::printf("elements %zu, cells %zu, CVODE steps %ld, steady at %.1f s (imbalance %.2e), die %.2f bar\n",
              screw.elements.size(), screw.cells(), res.steps, res.steady_at_s.empty() ? -1.0 : res.steady_at_s[0],
              last.imbalance, last.die_pressure_Pa * 1e-5);
  std::printf("wall time to steady state: %.4f s (best of %d); target < 0.2 s: %s\n", best, repeats,
              best < 0.2 ? "met" : "NOT met");
  return best < 0.2 ? 0 : 1;
}
