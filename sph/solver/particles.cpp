#include "sph/solver/particles.hpp"

namespace tsesim::sph {

void Particles::resize(std::size_t n) {
  for (auto* a : {&x, &y, &z, &vx, &vy, &vz, &rho, &vtx, &vty, &vtz, &rhot, &ax, &ay, &az, &drho, &p})
    a->assign(n, 0.0);
  label.assign(n, 0);
}

}  // namespace tsesim::sph
