#include "sph/solver/kernel.hpp"

#include "common/errors.hpp"

namespace tsesim::sph {

KernelKind kernel_from_name(const std::string& name) {
  if (name == "cubic_spline") return KernelKind::cubic_spline;
  if (name == "wendland_c2") return KernelKind::wendland_c2;
  throw InputError("kernel: expected \"cubic_spline\" or \"wendland_c2\", got \"" + name + "\"");
}

std::string kernel_name(KernelKind k) { return k == KernelKind::wendland_c2 ? "wendland_c2" : "cubic_spline"; }

}  // namespace tsesim::sph
