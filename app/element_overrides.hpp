#pragma once
// The per-element options of tsesim calibrate (--element-dx-mm C15-SG=0.10, repeatable): one element's value in
// place of the campaign's.
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace tsesim::app {

// The options as given, ID=VALUE each.
struct ElementOverrideArgs {
  std::vector<std::string> dx_mm, r0_over_dx, pbg_Pa, points, extra_points, mixing_rev, spin_up_rev, max_rev;
};

// The same, ID -> value.
struct ElementOverrides {
  using Values = std::map<std::string, double>;
  Values dx_mm, r0_over_dx, pbg_Pa, points, extra_points, mixing_rev, spin_up_rev, max_rev;
  // Each option's name and values.
  std::vector<std::pair<const char*, const Values*>> by_option() const;
};

// InputError naming the option and what it expects where a pair is not ID=VALUE or its value is out of range.
ElementOverrides parse_element_overrides(const ElementOverrideArgs& args);

// The value of `id` in `of`, else `otherwise`.
double value_at(const ElementOverrides::Values& of, const std::string& id, double otherwise);
std::optional<double> optional_at(const ElementOverrides::Values& of, const std::string& id);

}  // namespace tsesim::app
