#pragma once
// Left-handed (back-conveying) elements from their right-handed twins, without simulating them.
//
// The left-handed element is the mirror image of the right-handed one in a plane z = const, turning the same
// way. Reflect the whole Stokes problem by z -> -z: the geometry becomes the twin, the in-plane wall velocities
// (the rotation) are unchanged, and v_z, the body force f_z and every axial pressure difference change sign, while
// |v| and the dissipation do not. Stokes flow has one solution per boundary data, so the twin's flow is the mirrored
// one: V*' = -V*, Δp*' = -Δp*, P*' = P*. Put into the characteristics:
//   Δp*' = -A2 (1 - V*/A1) = -A2 (1 - V*'/(-A1))   ->  A1' = -A1, A2' = -A2
//   P*'  =  B2 (1 - V*/B1) =  B2 (1 - V*'/(-B1))   ->  B1' = -B1, B2' = B2
//   Δp*' = A0 V* = -A0 V*'                         ->  A0' = A0;  P*' = B0 -> B0' = B0
// Standard errors and R^2 are unchanged, and the map is its own inverse. Segregation rates k are unchanged too
// (the mirror swaps the two axial halves, and S is symmetric in the species).
//
// A kneading block of z-flighted discs with stagger θ mirrors to stagger -θ, which is 360°/z - θ since a disc
// repeats after 360°/z. An element that is its own mirror image conveys nothing: A2 = -A2 forces A2 = 0, the
// line through the origin. That is the flow-neutral rule: kneading blocks with θ ≡ 0 or θ ≡ 180°/z
// (mod 360°/z), e.g. K60 for three flights and K90 for two. Conveying elements change hand and are never neutral.
#include "calib/characteristic_fit.hpp"

namespace tsesim::calib {

enum class ElementKind { conveying, kneading };

Characteristic mirror_to_other_hand(const Characteristic& c);

// Stagger of the mirrored kneading block, in [0, 360/z).
double mirror_stagger_deg(double stagger_deg, int flights);

// True for an element that is its own mirror image (stagger_deg is ignored for conveying elements).
bool is_flow_neutral(ElementKind kind, double stagger_deg, int flights);

}  // namespace tsesim::calib
