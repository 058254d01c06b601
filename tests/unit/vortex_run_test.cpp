// Cylinder + vortices over time: invariants, symmetries, reversibility, the orbit rate, the
// ejected pair leaving, exact ejection times and the inside-the-body error.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "sim/vortex_system.h"

using namespace ambient::sim;
using C = std::complex<double>;

namespace {

constexpr double kPi = std::numbers::pi;
const IntegratorOptions kTight{1e-10, 1e-12};

// three vortices of mixed sign (Σκ ≠ 0) round a free, moving, spinning body
VortexSystemSpec threeVortices() {
  VortexSystemSpec s;
  s.body.u = 0.1;
  s.body.v = -0.05;
  s.body.spin = 0.3;
  s.vortices = {{1.5, 0.2, 1.0}, {-1.3, 0.9, -0.7}, {0.3, -2.0, 0.5}};
  return s;
}

}  // namespace

// (the impulse is checked from finite differences of the path in vortex_newton_test: the
// stored impulse L gives U = (L - P_v)/c, so recomputing L from U would check nothing)
TEST(VortexRun, EnergyIsConservedAndTheSpinConstantBetweenEjections) {
  VortexRun run(threeVortices(), kTight);
  const VortexDiagnostics d0 = run.state().diagnostics();
  double dE = 0, moved = 0;
  for (int i = 1; i <= 200; ++i) {
    ASSERT_TRUE(run.advanceTo(0.1 * i)) << run.status().message;
    const VortexDiagnostics d = run.state().diagnostics();
    dE = std::max(dE, std::abs(d.energy - d0.energy));
    moved = std::max(moved, std::abs(run.state().centre()));
  }
  EXPECT_GT(moved, 0.5);   // the body really moved and U changed along the way
  EXPECT_LT(dE, 1e-9);
  EXPECT_NEAR(run.state().heading(), 0.3 * 20.0, 1e-9);   // no torque: constant spin
}

TEST(VortexRun, EnergyIsSensitiveToTheBodyVelocity) {
  // a 1 % error in U shows in E far above the 1e-9 bound, so the conservation test can fail
  VortexRun run(threeVortices(), kTight);
  const double e0 = run.state().diagnostics().energy;
  ASSERT_TRUE(run.advanceTo(5.0));
  const VortexState& s = run.state();
  CylinderParams b;
  b.x = s.centre().real();
  b.y = s.centre().imag();
  const C U = s.bodyVelocity() * 1.01;
  b.u = U.real();
  b.v = U.imag();
  std::vector<PointVortex> vs;
  for (int k = 0; k < s.size(); ++k) vs.push_back(s.vortex(k));
  EXPECT_GT(std::abs(VortexState::fromParams(b, vs).diagnostics().energy - e0), 1e-5);
}

TEST(VortexRun, TrajectoriesAreTranslationRotationAndMirrorInvariant) {
  const VortexSystemSpec base = threeVortices();
  VortexRun ref(base, kTight);
  ASSERT_TRUE(ref.advanceTo(6.0));
  const C shift{3.0, -2.0}, rot = std::polar(1.0, 1.1);
  struct Case {
    const char* name;
    C (*p)(C, C, C);
    bool mirror;
  };
  const Case cases[] = {
      {"translation", [](C z, C s, C) { return z + s; }, false},
      {"rotation", [](C z, C, C r) { return r * z; }, false},
      {"mirror", [](C z, C, C) { return std::conj(z); }, true},
  };
  for (const Case& c : cases) {
    VortexSystemSpec s = base;
    const C zc = c.p({s.body.x, s.body.y}, shift, rot);
    // velocities map like points minus the origin's image
    const C U = c.p({s.body.u, s.body.v}, shift, rot) - c.p({0, 0}, shift, rot);
    s.body.x = zc.real(), s.body.y = zc.imag(), s.body.u = U.real(), s.body.v = U.imag();
    if (c.mirror) s.body.spin = -s.body.spin;
    for (PointVortex& v : s.vortices) {
      const C z = c.p({v.x, v.y}, shift, rot);
      v = {z.real(), z.imag(), c.mirror ? -v.kappa : v.kappa};
    }
    VortexRun run(s, kTight);
    ASSERT_TRUE(run.advanceTo(6.0)) << c.name;
    const VortexState& a = ref.state();
    const VortexState& b = run.state();
    EXPECT_LT(std::abs(b.centre() - c.p(a.centre(), shift, rot)), 1e-8) << c.name;
    for (int k = 0; k < a.size(); ++k)
      EXPECT_LT(std::abs(C(b.x()[k], b.y()[k]) - c.p(C(a.x()[k], a.y()[k]), shift, rot)), 1e-8)
          << c.name << " vortex " << k + 1;
  }
}

TEST(VortexRun, TimeReversible) {
  // forward to T, flip the motion (mirror the circulations, reverse U and the spin), run T more:
  // the reversed flow retraces the path back to the start
  VortexSystemSpec s = threeVortices();
  VortexRun fwd(s, kTight);
  ASSERT_TRUE(fwd.advanceTo(4.0));
  const VortexState& e = fwd.state();
  VortexSystemSpec b;
  b.body.x = e.centre().real();
  b.body.y = e.centre().imag();
  b.body.u = -e.bodyVelocity().real();
  b.body.v = -e.bodyVelocity().imag();
  b.body.theta = e.heading();
  b.body.spin = -s.body.spin;
  for (int k = 0; k < e.size(); ++k) b.vortices.push_back({e.x()[k], e.y()[k], -e.kappa()[k]});
  VortexRun back(b, kTight);
  ASSERT_TRUE(back.advanceTo(4.0));
  const VortexState& r = back.state();
  EXPECT_GT(std::abs(e.centre() - C(s.body.x, s.body.y)), 0.2);   // it did go somewhere
  EXPECT_LT(std::abs(r.centre() - C(s.body.x, s.body.y)), 1e-8);
  EXPECT_LT(std::abs(r.bodyVelocity() + C(s.body.u, s.body.v)), 1e-8);
  EXPECT_NEAR(r.heading(), 0.0, 1e-9);
  for (int k = 0; k < r.size(); ++k)
    EXPECT_LT(std::abs(C(r.x()[k], r.y()[k]) - C(s.vortices[k].x, s.vortices[k].y)), 1e-8);
}

TEST(VortexRun, SingleVortexOrbitsAFixedCylinderClockwiseForPositiveKappa) {
  // Ω = −κR²/(2π r²(r² − R²)): κ > 0 (counter-clockwise) orbits clockwise, since the image −κ
  // at R²/r inside the wall is nearer than the +κ at the centre
  for (double r : {1.3, 2.0}) {
    VortexSystemSpec s;
    s.body.m = 1e14;   // m → ∞: the body stays put
    s.body.R = 1;
    s.vortices = {{r, 0.0, 1.0}};
    const double omega = -1.0 * 1 / (2 * kPi * r * r * (r * r - 1));
    const double T = 2 * kPi / std::abs(omega);
    VortexRun run(s, kTight);
    ASSERT_TRUE(run.advanceTo(0.25 * T));
    const C z = C(run.state().x()[0], run.state().y()[0]);
    EXPECT_NEAR(std::abs(z), r, 1e-9);
    EXPECT_NEAR(std::arg(z), omega * 0.25 * T, 1e-8) << "r=" << r;   // −π/2: a quarter, clockwise
    EXPECT_LT(std::abs(run.state().centre()), 1e-10);
  }
}

TEST(VortexRun, EjectedPairLeavesAndTheRestOfTheRecoilArrives) {
  VortexSystemSpec s;
  s.body.m = kPi;
  s.ejection.controller = EjectionController::Fixed;
  s.ejection.count = 1;
  s.ejection.first = 0.5;
  VortexRun run(s, kTight);
  ASSERT_TRUE(run.advanceTo(0.5));
  ASSERT_EQ(run.ejections().size(), 1u);
  EXPECT_EQ(run.ejections()[0].t, 0.5);
  EXPECT_NEAR(run.state().bodyVelocity().real(), -0.00606670212, 1e-10);
  // only about a quarter of the recoil arrives at the jump; |U| → ≈ 0.0239 as the pair leaves
  ASSERT_TRUE(run.advanceTo(300.0)) << run.status().message;
  EXPECT_GT(run.state().minGap(), 50.0);
  EXPECT_NEAR(std::abs(run.state().bodyVelocity()), 0.0239, 0.0003);
  EXPECT_LT(run.state().bodyVelocity().real(), 0);
}

TEST(VortexRun, EjectionsHappenAtTheirExactTimesWhateverTheSampling) {
  // sampled finely or not at all before the ejection, the trajectory is the same
  VortexSystemSpec s;
  s.vortices = {{2.0, 0.5, 0.6}};
  s.ejection.controller = EjectionController::Schedule;
  s.ejection.schedule = {{2.37, 0.5, 1.0}, {0.91, -0.3, 0.0}};   // unsorted on purpose
  VortexRun coarse(s, kTight), fine(s, kTight);
  for (int i = 1; i <= 400; ++i) ASSERT_TRUE(fine.advanceTo(0.01 * i));
  ASSERT_TRUE(coarse.advanceTo(4.0));
  ASSERT_EQ(coarse.ejections().size(), 2u);
  EXPECT_EQ(coarse.ejections()[0].t, 0.91);
  EXPECT_EQ(coarse.ejections()[0].gamma, -0.3);
  EXPECT_EQ(coarse.ejections()[1].t, 2.37);
  EXPECT_EQ(coarse.state().size(), 5);
  for (int k = 0; k < 5; ++k)
    EXPECT_LT(std::abs(C(coarse.state().x()[k] - fine.state().x()[k],
                         coarse.state().y()[k] - fine.state().y()[k])),
              1e-8);
  EXPECT_TRUE(std::isinf(coarse.nextEjectionTime()));
  // the negative command ejected |Γ| = 0.3 (at α + π), +|Γ| first
  EXPECT_LT(coarse.state().kappa()[1], 0.31);
  EXPECT_GT(coarse.state().kappa()[1], 0.29);
}

TEST(VortexRun, VortexInsideTheBodyIsAnErrorNamingItAndTheTime) {
  VortexSystemSpec s;
  s.vortices = {{3.0, 0.0, 1.0}, {0.2, 0.3, 0.5}};
  VortexRun run(s, kTight);
  EXPECT_FALSE(run.status().ok);
  EXPECT_NE(run.status().message.find("vortex 2"), std::string::npos) << run.status().message;
  EXPECT_NE(run.status().message.find("t = 0"), std::string::npos) << run.status().message;
  EXPECT_FALSE(run.advanceTo(1.0));

  // forced in: an ejection with a negative stand-off puts the pair inside at t = 1.5
  VortexSystemSpec f;
  f.vortices = {{3.0, 0.0, 1.0}};
  f.ejection.controller = EjectionController::Fixed;
  f.ejection.count = 1;
  f.ejection.first = 1.5;
  f.ejection.d = -0.2;
  VortexRun forced(f, kTight);
  ASSERT_TRUE(forced.advanceTo(1.0));
  EXPECT_FALSE(forced.advanceTo(2.0));
  EXPECT_NE(forced.status().message.find("vortex 2"), std::string::npos) << forced.status().message;
  EXPECT_NE(forced.status().message.find("t = 1.5"), std::string::npos) << forced.status().message;
  EXPECT_EQ(forced.status().t_fail, 1.5);
}
