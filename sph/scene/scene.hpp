#pragma once
// A scene file (JSON, validated through common/config.hpp): walls, fluid, numerics, body force, duration and
// outputs. Every dimensional key names its unit; the solver receives SI.
#include <filesystem>

#include <nlohmann/json.hpp>

#include "sph/solver/simulation.hpp"

namespace tsesim::sph {

struct SceneOutput {
  double interval = 0.0;             // time-series sampling [s]
  bool vtk = false;                  // ParaView particle files
  double vtk_interval = 0.0;         // [s]
  double checkpoint_interval = 0.0;  // [s]; 0: only on SIGINT/SIGTERM
};

struct Scene {
  Setup setup;  // particles filled
  double duration = 0.0;  // [s]
  SceneOutput output;
  nlohmann::json resolved;  // the inputs in SI, for run.json
  std::string file;         // the scene file, for errors
};

// Throws config::ConfigError naming the file, the JSON pointer and what was expected.
Scene load_scene(const std::filesystem::path& path);

}  // namespace tsesim::sph
