#pragma once
// What a calibration campaign's runs become (tsesim calibrate): the fits of the simulated elements, the library's
// elements with the left-handed twins mirrored from theirs, and the exit status.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "calib/campaign.hpp"
#include "calib/element_calibration.hpp"
#include "calib/element_point_runner.hpp"
#include "calib/element_selection.hpp"

namespace tsesim::app {

// The simulated elements, in the selection's order: each one's run setup, plan task and config.
struct ElementPlans {
  std::vector<calib::ElementRunSetup> setups;
  std::vector<calib::ElementTask> tasks;
  std::vector<nlohmann::json> configs;
  nlohmann::json characteristic_runs = nlohmann::json::object();  // each one's spin-up and revolution limit
};

// The fitted elements by ID; a failed run or fit is a message, and the worst failure sets the exit status.
struct ElementFits {
  std::map<std::string, calib::CalibratedElement> done;
  std::vector<std::string> failures;
  calib::Failure worst = calib::Failure::none;
};

// The library's elements in its order, the mirrored twins included, and the ones it lacks.
struct LibraryContents {
  std::vector<calib::CalibratedElement> elements;
  std::vector<std::string> missing;
};

// `results` are those of calib::run_campaign for `plans.tasks`.
ElementFits fit_elements(const ElementPlans& plans, const std::vector<calib::ElementCampaign>& results);

// A left-handed twin takes its own config from `elements_dir` (configs/elements/<machine>) when it has one.
LibraryContents assemble_library(const calib::ElementSelection& sel, const ElementPlans& plans,
                                 const ElementFits& fits, const std::filesystem::path& elements_dir);

// 0 when every element is in the library. Else, on the output rank, the failures and what became of the library
// (`written` or not) are thrown as the worst failure's error; another rank returns its exit code.
int campaign_status(const ElementFits& fits, const LibraryContents& library, bool written);

}  // namespace tsesim::app
