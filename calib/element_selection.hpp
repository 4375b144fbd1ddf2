#pragma once
// Which elements a calibration simulates for the elements asked of it. A name <ID>-LH is a left-handed twin: it
// is derived from <ID> by mirror symmetry (mirror.hpp), never simulated for the library, so <ID> is simulated
// (and listed in the library, just before its twin, when it was not asked for). With `check_mirror` an -LH
// element that has a config of its own is simulated as well, to check the mirror rule against it.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace tsesim::calib {

inline constexpr const char* kLeftHandSuffix = "-LH";

struct ElementSelection {
  std::vector<std::string> library;                  // the library's elements, in order
  std::vector<std::string> simulate;                 // the IDs to run
  std::map<std::string, std::string> mirrored_from;  // -LH name -> its twin
};

// The IDs of configs/elements/<machine>/*.json under `config_root`, sorted. InputError when there are none.
std::vector<std::string> machine_catalog(const std::filesystem::path& config_root, const std::string& machine);

// InputError for a name that is not in the catalog (nor the -LH twin of one that is).
ElementSelection select_elements(const std::vector<std::string>& requested, const std::vector<std::string>& catalog,
                                 bool check_mirror);

}  // namespace tsesim::calib
