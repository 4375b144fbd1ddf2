#include "calib/mirror.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "common/errors.hpp"

namespace tsesim::calib {
namespace {

// θ reduced to [0, 360/z).
double reduce(double deg, int flights) {
  if (flights < 1) throw InputError(fmt::format("flights must be at least 1, got {}", flights));
  if (!std::isfinite(deg)) throw InputError("stagger angle must be finite");
  const double period = 360.0 / flights;
  const double r = std::fmod(deg, period);
  return r < 0.0 ? r + period : r;
}

Estimate negated(Estimate e) { return {-e.value, e.stderr_value}; }

}  // namespace

Characteristic mirror_to_other_hand(const Characteristic& c) {
  Characteristic m = c;
  m.A1 = negated(c.A1);
  m.A2 = negated(c.A2);
  m.B1 = negated(c.B1);
  return m;
}

double mirror_stagger_deg(double stagger_deg, int flights) { return reduce(-reduce(stagger_deg, flights), flights); }

bool is_flow_neutral(ElementKind kind, double stagger_deg, int flights) {
  if (kind == ElementKind::conveying) return false;
  // Self-mirror: θ ≡ -θ (mod 360/z). The tolerance absorbs the rounding of angles written in degrees.
  const double period = 360.0 / flights;
  const double d = std::abs(reduce(stagger_deg, flights) - mirror_stagger_deg(stagger_deg, flights));
  return std::min(d, period - d) < 1e-9 * period;
}

}  // namespace tsesim::calib
