#pragma once
// Nonholonomic momentum dynamics of one beanie on a free platform (thesis eq. 3.16 and the
// constants below 3.17), as corrected in docs/model/beanie.md.
#include "sim/beanie_system.h"

namespace ambient::sim {

// d = m(B+C) + M(m a² + B + C) and D = B(m M a² + C(m+M)), the denominators of the reduced
// system (unity parameters, M = 1: d = 5, D = 3). The ν's need the thesis' formulas and are not
// provided.
struct ReducedConstants {
  double d = 0;
  double D = 0;
};
ReducedConstants reducedConstants(const BeanieParams& b, double M);

// Momenta of a single beanie (frame of the beanie, eq. 3.14) with the rotor rate they need.
struct BeanieMomenta {
  double J_LT = 0, J_RW = 0, J_X = 0, J_Y = 0;  // kg·m/s, kg·m²/s
  double phid = 0;                             // rotor rate relative to the body, rad/s
};

// Their rates from the corrected eq. 3.16, with W = J_RW − B φ̇:
//   θ̇ = ((m+M) W − m a J_Y)/d,  J̇_LT = m θ̇ (M a W + (B+C) J_Y)/d,  J̇_RW = −a θ̇ J_LT,
//   J̇_X = θ̇ J_Y,  J̇_Y = −θ̇ J_X  (the printed J̇_X has the wrong sign on its (m+M) W term).
struct MomentumRates {
  double thetad = 0;
  double J_LT = 0, J_RW = 0, J_X = 0, J_Y = 0;  // time derivatives
};
MomentumRates momentumRates(const BeanieParams& b, double M, const BeanieMomenta& j);

}  // namespace ambient::sim
