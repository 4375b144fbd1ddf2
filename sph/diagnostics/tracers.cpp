#include "sph/diagnostics/tracers.hpp"

#include <fmt/format.h>

#include "common/errors.hpp"

namespace tsesim::diag {

TracerKind parse_tracer_kind(const std::string& name) {
  if (name == "axial") return TracerKind::axial;
  if (name == "cross") return TracerKind::cross;
  if (name == "quarter") return TracerKind::quarter;
  throw InputError(fmt::format("tracer '{}': expected one of axial, cross, quarter", name));
}

std::string tracer_name(TracerKind kind) {
  switch (kind) {
    case TracerKind::axial:
      return "axial";
    case TracerKind::cross:
      return "cross";
    case TracerKind::quarter:
      return "quarter";
  }
  return {};
}

int species_count(TracerKind kind) { return kind == TracerKind::quarter ? 4 : 2; }

std::vector<std::uint8_t> tracer_labels(TracerKind kind, std::span<const double> x, std::span<const double> z,
                                        const TracerCell& cell) {
  if (x.size() != z.size()) throw InputError(fmt::format("tracers: {} x but {} z values", x.size(), z.size()));
  if (!(cell.z_max_m > cell.z_min_m)) throw InputError("tracers: the cell needs z_max > z_min");
  if (!(cell.centerline_distance_m > 0.0)) throw InputError("tracers: the centerline distance must be positive");
  const double z_mid = 0.5 * (cell.z_min_m + cell.z_max_m);
  const double x_mid = 0.5 * cell.centerline_distance_m;
  std::vector<std::uint8_t> label(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const auto upper = static_cast<std::uint8_t>(z[i] >= z_mid);
    const auto right = static_cast<std::uint8_t>(x[i] >= x_mid);
    switch (kind) {
      case TracerKind::axial:
        label[i] = upper;
        break;
      case TracerKind::cross:
        label[i] = right;
        break;
      case TracerKind::quarter:
        label[i] = static_cast<std::uint8_t>(2 * upper + right);
        break;
    }
  }
  return label;
}

}  // namespace tsesim::diag
