#include "calib/element_selection.hpp"

#include <algorithm>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "common/errors.hpp"

namespace tsesim::calib {

namespace fs = std::filesystem;

std::vector<std::string> machine_catalog(const fs::path& config_root, const std::string& machine) {
  const fs::path dir = config_root / "elements" / machine;
  std::vector<std::string> ids;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_regular_file() && it->path().extension() == ".json") ids.push_back(it->path().stem().string());
  if (ids.empty()) throw InputError(fmt::format("machine \"{}\": no element configs in {}", machine, dir.string()));
  std::sort(ids.begin(), ids.end());
  return ids;
}

ElementSelection select_elements(const std::vector<std::string>& requested, const std::vector<std::string>& catalog,
                                 bool check_mirror) {
  const auto known = [&](const std::string& id) { return std::find(catalog.begin(), catalog.end(), id) != catalog.end(); };
  const auto add = [](std::vector<std::string>& list, const std::string& id) {
    if (std::find(list.begin(), list.end(), id) == list.end()) list.push_back(id);
  };
  const std::string suffix = kLeftHandSuffix;
  ElementSelection s;
  for (const auto& id : requested) {
    const bool left = id.size() > suffix.size() && id.ends_with(suffix);
    if (!left) {
      if (!known(id))
        throw InputError(fmt::format("element \"{}\" is not in the catalog ({})", id, fmt::join(catalog, ", ")));
      add(s.library, id);
      add(s.simulate, id);
      continue;
    }
    const std::string twin = id.substr(0, id.size() - suffix.size());
    if (!known(twin))
      throw InputError(fmt::format("element \"{}\": its right-handed twin \"{}\" is not in the catalog ({})", id, twin,
                                   fmt::join(catalog, ", ")));
    add(s.library, twin);
    add(s.library, id);
    add(s.simulate, twin);
    if (check_mirror && known(id)) add(s.simulate, id);
    s.mirrored_from[id] = twin;
  }
  return s;
}

}  // namespace tsesim::calib
