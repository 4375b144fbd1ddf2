#include "app/element_overrides.hpp"

#include <cmath>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "common/config.hpp"
#include "common/errors.hpp"

namespace tsesim::app {
namespace {

// ID=VALUE pairs of a repeatable per-element option, VALUE finite and positive (or zero, where `zero_allowed`).
ElementOverrides::Values per_element(const std::vector<std::string>& pairs, const char* option, const char* value,
                                     bool zero_allowed = false) {
  const config::Range range = zero_allowed ? config::Range::non_negative() : config::Range::positive();
  ElementOverrides::Values m;
  for (const auto& s : pairs) {
    const auto eq = s.find('=');
    double v = 0.0;
    if (eq == std::string::npos || eq == 0 || !CLI::detail::lexical_cast(s.substr(eq + 1), v) || !range.contains(v))
      throw InputError(
          fmt::format("{} \"{}\": expected ID={} with {} {}", option, s, value, value, range.describe()));
    m[s.substr(0, eq)] = v;
  }
  return m;
}

}  // namespace

std::vector<std::pair<const char*, const ElementOverrides::Values*>> ElementOverrides::by_option() const {
  return {{"--element-dx-mm", &dx_mm},           {"--element-repulsion-r0-over-dx", &r0_over_dx},
          {"--element-pbg-Pa", &pbg_Pa},         {"--element-points", &points},
          {"--element-extra-points", &extra_points}, {"--element-mixing-rev", &mixing_rev},
          {"--element-spin-up-rev", &spin_up_rev}, {"--element-max-rev", &max_rev}};
}

ElementOverrides parse_element_overrides(const ElementOverrideArgs& args) {
  ElementOverrides o;
  o.dx_mm = per_element(args.dx_mm, "--element-dx-mm", "MM");
  o.r0_over_dx = per_element(args.r0_over_dx, "--element-repulsion-r0-over-dx", "R");
  o.pbg_Pa = per_element(args.pbg_Pa, "--element-pbg-Pa", "PA");
  o.points = per_element(args.points, "--element-points", "N");
  for (const auto& [id, n] : o.points)
    if (n != std::floor(n) || n < 2 || n > 20)
      throw InputError(
          fmt::format("--element-points {}={:g}: expected a whole number of points from 2 to 20", id, n));
  o.extra_points = per_element(args.extra_points, "--element-extra-points", "N", true);
  for (const auto& [id, n] : o.extra_points)
    if (n != std::floor(n) || n > 10)
      throw InputError(fmt::format("--element-extra-points {}={:g}: expected a whole number from 0 to 10", id, n));
  o.mixing_rev = per_element(args.mixing_rev, "--element-mixing-rev", "R");
  o.spin_up_rev = per_element(args.spin_up_rev, "--element-spin-up-rev", "REV", true);
  o.max_rev = per_element(args.max_rev, "--element-max-rev", "REV");
  return o;
}

double value_at(const ElementOverrides::Values& of, const std::string& id, double otherwise) {
  const auto it = of.find(id);
  return it == of.end() ? otherwise : it->second;
}

std::optional<double> optional_at(const ElementOverrides::Values& of, const std::string& id) {
  const auto it = of.find(id);
  return it == of.end() ? std::nullopt : std::optional<double>(it->second);
}

}  // namespace tsesim::app
