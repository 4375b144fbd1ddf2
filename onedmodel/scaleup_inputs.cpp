#include "onedmodel/scaleup_inputs.hpp"

#include <fmt/format.h>

#include "common/config.hpp"

namespace tsesim::oned {

std::filesystem::path library_or_shipped(const std::string& given, const std::string& machine, const std::string& option) {
  if (!given.empty()) return config::resolve(given, "library");
  const auto shipped = config::config_root() / "library" / (machine + ".json");
  if (!std::filesystem::is_regular_file(shipped))
    throw InputError(fmt::format(
        "the shipped element library for machine \"{}\" ({}) is not there yet; the SPH calibrator produces it. "
        "Pass a library with {} FILE (schema: configs/library/SCHEMA.md; made-up test libraries: "
        "tests/onedmodel/data/test_library.json, tests/scaleup/data/micro27_test_library.json)",
        machine, shipped.string(), option));
  return shipped;
}

}  // namespace tsesim::oned
