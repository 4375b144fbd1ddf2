#include "app/calibrate_results.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include "common/config.hpp"
#include "common/errors.hpp"
#include "common/parallel.hpp"

namespace tsesim::app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Unstable beats bad input beats internal: the exit code says the most specific thing.
int severity(calib::Failure f) {
  return f == calib::Failure::unstable ? 3 : f == calib::Failure::input ? 2 : f == calib::Failure::internal ? 1 : 0;
}
calib::Failure worse(calib::Failure a, calib::Failure b) { return severity(b) > severity(a) ? b : a; }
int exit_code(calib::Failure f) {
  return f == calib::Failure::unstable ? kExitUnstable : f == calib::Failure::input ? kExitInputError : 1;
}

// The geometry of a left-handed twin: its own config when it has one, else the twin's with the hand turned.
json left_config(const calib::ElementSelection& sel, const ElementPlans& plans, const fs::path& elements_dir,
                 const std::string& id, const std::string& twin) {
  const fs::path own = elements_dir / (id + ".json");
  if (fs::is_regular_file(own)) return config::load(own).raw();
  json c = plans.configs[std::find(sel.simulate.begin(), sel.simulate.end(), twin) - sel.simulate.begin()];
  c["name"] = id;
  c["hand"] = c.value("hand", "right") == "right" ? "left" : "right";
  c["note"] = fmt::format("the mirror image of {} (no config of its own)", twin);
  return c;
}

// Left-handed `id` mirrored from the fit of `twin`, and compared with its own fit where it was simulated too
// (--check-mirror).
calib::CalibratedElement mirrored_twin(const calib::ElementSelection& sel, const ElementPlans& plans,
                                       const ElementFits& fits, const fs::path& elements_dir, const std::string& id,
                                       const std::string& twin) {
  auto lh = calib::mirrored_element(fits.done.at(twin), id, left_config(sel, plans, elements_dir, id, twin));
  if (fits.done.count(id)) {
    lh.provenance["mirror_check"] = calib::mirror_check(fits.done.at(id), lh);
    if (is_output_rank())
      spdlog::info("mirror check {} (simulated) against {} mirrored: {}", id, twin,
                   lh.provenance["mirror_check"].dump());
  }
  return lh;
}

}  // namespace

ElementFits fit_elements(const ElementPlans& plans, const std::vector<calib::ElementCampaign>& results) {
  ElementFits fits;
  for (std::size_t i = 0; i < plans.tasks.size(); ++i) {
    const auto& task = plans.tasks[i];
    if (!results[i].ok()) {
      fits.failures.push_back(results[i].message);
      fits.worst = worse(fits.worst, results[i].failure);
      continue;
    }
    try {
      fits.done.emplace(task.name, calib::calibrate_element(task.name, plans.setups[i].geometry, plans.configs[i],
                                                            results[i], task.neutral,
                                                            results[i].points.front().inputs));
    } catch (const std::exception& e) {  // e.g. points that do not fix a line
      fits.failures.push_back(fmt::format("{}: the fit failed: {}", task.name, e.what()));
      fits.worst = worse(fits.worst, calib::Failure::internal);
    }
  }
  return fits;
}

LibraryContents assemble_library(const calib::ElementSelection& sel, const ElementPlans& plans,
                                 const ElementFits& fits, const fs::path& elements_dir) {
  LibraryContents library;
  for (const auto& id : sel.library) {
    const auto twin = sel.mirrored_from.find(id);
    const bool mirrored = twin != sel.mirrored_from.end();
    if (!fits.done.count(mirrored ? twin->second : id))
      library.missing.push_back(id);
    else if (mirrored)
      library.elements.push_back(mirrored_twin(sel, plans, fits, elements_dir, id, twin->second));
    else
      library.elements.push_back(fits.done.at(id));
  }
  return library;
}

namespace {

// What became of the library, for the campaign's error: written or not, and which elements it lacks.
std::string library_outcome(const LibraryContents& library, bool written) {
  const auto& missing = library.missing;
  if (missing.empty()) return written ? "library written" : "library not written";
  if (written) return fmt::format("library written without {} (--partial)", fmt::join(missing, ", "));
  return fmt::format("library not written: {} not calibrated{}", fmt::join(missing, ", "),
                     library.elements.empty() ? "" : " (--partial writes the rest)");
}

}  // namespace

int campaign_status(const ElementFits& fits, const LibraryContents& library, bool written) {
  if (fits.failures.empty() && library.missing.empty()) return 0;
  const std::string what = fmt::format("{}\n{}", fmt::join(fits.failures, "\n"), library_outcome(library, written));
  if (!is_output_rank()) return exit_code(fits.worst);
  if (fits.worst == calib::Failure::unstable) throw UnstableRunError(what);
  if (fits.worst == calib::Failure::input) throw InputError(what);
  throw std::runtime_error(what);
}

}  // namespace tsesim::app
