#pragma once
// What one element run leaves behind, as JSON: its inputs (every option that changes the result, the run control
// included, so that a campaign can tell whether a cached run answers a request, and a rerun whether a checkpoint
// is its own) and its summary (issue 5's `summary.json`). `tsesim element`
// and `tsesim calibrate` write the same documents.
#include <string>

#include <nlohmann/json.hpp>

#include "sph/scene/element_run.hpp"

namespace tsesim::sph {

nlohmann::json element_run_inputs(const std::string& element, const ElementScene& scene, const ElementRunOptions& o,
                                  const ElementRunControl& c);

nlohmann::json element_run_summary(const std::string& element, const ElementScene& scene, const Simulation& sim,
                                   const ElementRunOptions& o, const ElementRunControl& c, const ElementRunResult& r);

}  // namespace tsesim::sph
