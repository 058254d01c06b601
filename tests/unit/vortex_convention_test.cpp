// What κ means: the circulation of the flow round a small loop about a vortex, counter-clockwise
// positive, with no flux through the loop. This pins the corrections of the thesis' point-vortex
// potential (eq. 2.23 is a sink, not a vortex), of the velocity (eq. 2.24 lacks the conjugate:
// u − iv = dw/dz) and of its Γ (eqs. 5.4/5.5: 2π times the circulation, clockwise positive).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "sim/vortex_system.h"

using namespace ambient::sim;
using C = std::complex<double>;

namespace {

// ∮ u·dl (circulation) and ∮ u·n dl (outward flux) of the model's fluid velocity on a circle
// of radius r about a world point, counter-clockwise, by the trapezoid rule (m²/s)
struct LoopIntegrals {
  double circulation = 0, flux = 0;
};

LoopIntegrals loop(const VortexState& s, C centre, double r) {
  const int n = 400;
  LoopIntegrals out;
  for (int i = 0; i < n; ++i) {
    const C e = std::polar(1.0, 2 * std::numbers::pi * i / n);
    const C u = s.fluidVelocity(centre + r * e);
    const double dl = 2 * std::numbers::pi * r / n;
    out.circulation += std::real(std::conj(C(0, 1) * e) * u) * dl;   // tangent i e
    out.flux += std::real(std::conj(e) * u) * dl;                     // normal e
  }
  return out;
}

}  // namespace

TEST(VortexConvention, CirculationRoundAVortexIsKappaCounterClockwiseWithNoFlux) {
  // a loop of radius 0.3 about each vortex of either sign, with the body and the other vortex
  // outside it (their flow is smooth there and adds nothing to either integral)
  const std::vector<PointVortex> vs{{3.0, 0.5, 0.8}, {-2.5, -1.0, -1.3}};
  const VortexState s = VortexState::fromParams(CylinderParams{}, vs);
  for (const PointVortex& v : vs) {
    const LoopIntegrals l = loop(s, {v.x, v.y}, 0.3);
    EXPECT_NEAR(l.circulation, v.kappa, 1e-10) << "κ = " << v.kappa;
    EXPECT_NEAR(l.flux, 0.0, 1e-10) << "κ = " << v.kappa;
  }
  // a loop round the body alone: the image system carries no net circulation
  const LoopIntegrals body = loop(s, {0, 0}, 1.2);
  EXPECT_NEAR(body.circulation, 0.0, 1e-10);
  EXPECT_NEAR(body.flux, 0.0, 1e-10);
}
