// Corrected momentum equations (thesis eq. 3.16) and reduced constants (below eq. 3.17).
#include "sim/beanie_momenta.h"

namespace ambient::sim {

ReducedConstants reducedConstants(const BeanieParams& b, double M) {
  ReducedConstants r;
  r.d = b.m * (b.B + b.C) + M * (b.m * b.a * b.a + b.B + b.C);
  r.D = b.B * (b.m * M * b.a * b.a + b.C * (b.m + M));
  return r;
}

MomentumRates momentumRates(const BeanieParams& b, double M, const BeanieMomenta& j) {
  // θ̇ first, then every rate is proportional to it
  const double d = reducedConstants(b, M).d;
  const double w = j.J_RW - b.B * j.phid;
  MomentumRates r;
  r.thetad = ((b.m + M) * w - b.m * b.a * j.J_Y) / d;
  r.J_LT = b.m * r.thetad * (M * b.a * w + (b.B + b.C) * j.J_Y) / d;
  r.J_RW = -b.a * r.thetad * j.J_LT;
  r.J_X = r.thetad * j.J_Y;
  r.J_Y = -r.thetad * j.J_X;
  return r;
}

}  // namespace ambient::sim
