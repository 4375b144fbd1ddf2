#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "onedmodel/die.hpp"

using namespace tsesim::oned;

TEST(Die, CapillaryIsHagenPoiseuille) {
  // Vdot = π d^4 Δp / (128 η L)  <=>  K = 128 L / (π d^4).
  const double d = 2e-3, L = 5e-3;
  EXPECT_NEAR(capillary_K(d, L) * std::numbers::pi * std::pow(d, 4) / (128.0 * L), 1.0, 1e-14);
}

TEST(Die, SquareDuctHasTheKnownShapeFactor) {
  // Square duct: Vdot = 0.421731 H^4 Δp / (12 η L) (Shah & London).
  const double H = 1e-3, L = 1e-2;
  EXPECT_NEAR(12.0 * L / (H * H * H * H * slit_K(H, H, L)), 0.421731, 2e-6);
}

TEST(Die, WideSlitTendsToTheParallelPlateLimit) {
  // Vdot = W H^3 Δp/(12 η L) (1 - 0.630 H/W) for W >> H.
  const double W = 0.1, H = 1e-3, L = 1e-2;
  const double plates = 12.0 * L / (W * H * H * H);
  EXPECT_NEAR(plates / slit_K(W, H, L), 1.0 - 0.630247 * H / W, 1e-6);
  // Width and height are interchangeable.
  EXPECT_DOUBLE_EQ(slit_K(W, H, L), slit_K(H, W, L));
}
