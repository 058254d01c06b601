// Cylinder + vortices at one instant: velocities against the formula of docs/model/vortex.md,
// no penetration, stream function, the pair speed, the ejection jump and the symmetries of the
// velocity field.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <random>

#include "sim/vortex_control.h"
#include "sim/vortex_system.h"

using namespace ambient::sim;
using C = std::complex<double>;

namespace {

constexpr double kPi = std::numbers::pi;
const C I{0, 1};

// vortices scattered outside the body (mixed signs, Σκ ≠ 0), body moving
VortexState scattered(int n, C centre, C U, unsigned seed, double R = 1.0) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> r(R + 0.05, R + 3.0), a(0, 2 * kPi), k(-1.0, 1.3);
  std::vector<PointVortex> vs;
  for (int i = 0; i < n; ++i) {
    const C z = centre + std::polar(r(rng), a(rng));
    vs.push_back({z.real(), z.imag(), k(rng)});
  }
  CylinderParams body;
  body.R = R;
  body.x = centre.real();
  body.y = centre.imag();
  body.u = U.real();
  body.v = U.imag();
  return VortexState::fromParams(body, vs);
}

// the formula of docs/model/vortex.md term by term with std::complex: conj(ζ̇_k)
C referenceVelocity(const VortexState& s, int k) {
  const double R = s.radius();
  const C zc = s.centre(), U = s.bodyVelocity();
  const C zk = C(s.x()[k], s.y()[k]) - zc;
  C w = U * R * R / (zk * zk);
  double ksum = 0;
  for (int j = 0; j < s.size(); ++j) {
    const C zj = C(s.x()[j], s.y()[j]) - zc;
    if (j != k) w -= I * s.kappa()[j] / (2 * kPi * (zk - zj));
    w += I * s.kappa()[j] / (2 * kPi * (zk - R * R / std::conj(zj)));
    ksum += s.kappa()[j];
  }
  w -= I * ksum / (2 * kPi * zk);
  return std::conj(w);
}

}  // namespace

TEST(VortexState, KernelMatchesThePagesFormula) {
  // odd n exercises the scalar tail of the vectorised loop
  for (int n : {1, 2, 7, 64, 133}) {
    const VortexState s = scattered(n, {0.7, -1.2}, {0.3, -0.2}, 11 + n, 1.3);
    std::vector<double> vx(n), vy(n);
    s.vortexVelocities(vx.data(), vy.data());
    for (int k = 0; k < n; ++k) {
      const C ref = referenceVelocity(s, k);
      EXPECT_NEAR(vx[k], ref.real(), 1e-12 * (1 + std::abs(ref))) << "n=" << n << " k=" << k;
      EXPECT_NEAR(vy[k], ref.imag(), 1e-12 * (1 + std::abs(ref))) << "n=" << n << " k=" << k;
    }
  }
}

TEST(VortexState, NoPenetrationOnTheBoundary) {
  // normal fluid velocity equals U·n on |z| = R, several vortices, moving body
  const VortexState s = scattered(9, {2.0, 1.0}, {0.4, -0.7}, 5, 1.5);
  const C U = s.bodyVelocity();
  ASSERT_GT(std::abs(U), 0.1);
  double worst = 0, scale = 0;
  for (int i = 0; i < 720; ++i) {
    const C n = std::polar(1.0, 2 * kPi * i / 720);
    const C z = s.centre() + (s.radius() * (1 + 1e-13)) * n;
    const C v = s.fluidVelocity(z);
    worst = std::max(worst, std::abs(std::real(v * std::conj(n)) - std::real(U * std::conj(n))));
    scale = std::max(scale, std::abs(v));
  }
  EXPECT_GT(scale, 0.1);   // the flow is not trivially zero there
  EXPECT_LT(worst, 1e-11);
}

TEST(VortexState, StreamFunctionGivesTheRelativeVelocityAndTheBodyIsAStreamline) {
  const VortexState s = scattered(6, {-0.5, 0.3}, {0.2, 0.5}, 8);
  const C U = s.bodyVelocity();
  // u_rel = ∂ψ/∂y, v_rel = −∂ψ/∂x at points in the fluid
  const double h = 1e-5;
  for (const C z : {C(1.7, 2.1), C(-3.0, 0.4), C(0.2, -2.6)}) {
    const C v = s.fluidVelocity(z) - U;
    const double dpsidx = (s.streamFunction(z + h) - s.streamFunction(z - h)) / (2 * h);
    const double dpsidy = (s.streamFunction(z + I * h) - s.streamFunction(z - I * h)) / (2 * h);
    EXPECT_NEAR(v.real(), dpsidy, 1e-7);
    EXPECT_NEAR(v.imag(), -dpsidx, 1e-7);
  }
  // ψ is constant on |z| = R in the body's frame
  const double psi0 = s.streamFunction(s.centre() + s.radius());
  for (int i = 1; i < 100; ++i)
    EXPECT_NEAR(s.streamFunction(s.centre() + std::polar(s.radius(), 0.0628 * i)), psi0, 1e-12);
}

TEST(VortexState, IsolatedPairMovesAtKappaOverTwoPiS) {
  // ±κ separated by s, far from a body that is effectively fixed
  CylinderParams body;
  body.m = 1e12;
  const double kappa = 0.8, sep = 0.3;
  const VortexState s = VortexState::fromParams(
      body, {{1000.0, sep / 2, kappa}, {1000.0, -sep / 2, -kappa}});
  double vx[2], vy[2];
  s.vortexVelocities(vx, vy);
  // +κ above −κ: the pair moves along +x (as an ejected pair moves outward)
  for (int k = 0; k < 2; ++k) {
    EXPECT_NEAR(vx[k], kappa / (2 * kPi * sep), 1e-6);
    EXPECT_NEAR(vy[k], 0.0, 1e-6);
  }
}

TEST(VortexState, EjectionJumpMatchesTheReferenceValues) {
  // body at rest, no vortices, m = π, Γ = 1, δα = d = 0.1
  CylinderParams body;
  body.m = kPi;
  const VortexState rest = VortexState::fromParams(body, {});
  const VortexState a0 = ejectPair(rest, 1.0, 0.0, 0.1, 0.1);
  EXPECT_NEAR(a0.bodyVelocity().real(), -0.00606670212, 1e-10);
  EXPECT_NEAR(a0.bodyVelocity().imag(), 0.0, 1e-10);
  const VortexState a60 = ejectPair(rest, 1.0, kPi / 3, 0.1, 0.1);
  EXPECT_NEAR(a60.bodyVelocity().real(), -0.00303335106, 1e-10);
  EXPECT_NEAR(a60.bodyVelocity().imag(), -0.00525391815, 1e-10);
  // L kept; the pair sits at r = R + d around α ± δα, +Γ first
  EXPECT_EQ(a60.impulse(), rest.impulse());
  ASSERT_EQ(a60.size(), 2);
  EXPECT_NEAR(std::arg(C(a60.x()[0], a60.y()[0])), kPi / 3 + 0.1, 1e-14);
  EXPECT_NEAR(std::abs(C(a60.x()[1], a60.y()[1])), 1.1, 1e-14);
  EXPECT_EQ(a60.kappa()[0], 1.0);
  // a negative command ejects |Γ| the other way: the body recoils along +x
  const VortexState neg = ejectPair(rest, -1.0, 0.0, 0.1, 0.1);
  EXPECT_NEAR(neg.bodyVelocity().real(), 0.00606670212, 1e-10);
  EXPECT_GT(neg.kappa()[0], 0);
}

TEST(VortexState, VelocitiesAreTranslationRotationAndMirrorInvariant) {
  const VortexState s = scattered(12, {0.0, 0.0}, {0.3, 0.1}, 3);
  const int n = s.size();
  std::vector<double> vx(n), vy(n), wx(n), wy(n);
  s.vortexVelocities(vx.data(), vy.data());
  CylinderParams body;
  // map every position p → T(p) and the impulse accordingly; velocities must map the same way
  auto check = [&](auto mapPoint, auto mapVector, bool mirror, const char* what) {
    std::vector<double> x(n), y(n), k(n);
    for (int i = 0; i < n; ++i) {
      const C p = mapPoint(C(s.x()[i], s.y()[i]));
      x[i] = p.real();
      y[i] = p.imag();
      k[i] = mirror ? -s.kappa()[i] : s.kappa()[i];
    }
    std::vector<PointVortex> vs;
    for (int i = 0; i < n; ++i) vs.push_back({x[i], y[i], k[i]});
    CylinderParams b = body;
    const C zc = mapPoint(s.centre()), U = mapVector(s.bodyVelocity());
    b.x = zc.real();
    b.y = zc.imag();
    b.u = U.real();
    b.v = U.imag();
    const VortexState t = VortexState::fromParams(b, vs);
    t.vortexVelocities(wx.data(), wy.data());
    for (int i = 0; i < n; ++i) {
      const C want = mapVector(C(vx[i], vy[i]));
      EXPECT_NEAR(wx[i], want.real(), 1e-12) << what << " " << i;
      EXPECT_NEAR(wy[i], want.imag(), 1e-12) << what << " " << i;
    }
  };
  const C shift{5.0, -3.0}, rot = std::polar(1.0, 0.7);
  check([&](C p) { return p + shift; }, [](C v) { return v; }, false, "translation");
  check([&](C p) { return rot * p; }, [&](C v) { return rot * v; }, false, "rotation");
  check([](C p) { return std::conj(p); }, [](C v) { return std::conj(v); }, true, "mirror");
}

TEST(VortexState, DiagnosticsReportGapAndImpulse) {
  CylinderParams body;
  body.u = 0.2;
  const VortexState s = VortexState::fromParams(body, {{2.0, 0.0, 1.0}, {0.0, -1.5, -0.5}});
  const VortexDiagnostics d = s.diagnostics();
  EXPECT_NEAR(d.min_gap, 0.5, 1e-15);
  EXPECT_EQ(d.n_vortices, 2);
  EXPECT_NEAR(d.u, 0.2, 1e-15);
  EXPECT_NEAR(d.Lx, s.impulse().real(), 1e-14);
  EXPECT_NEAR(d.Ly, s.impulse().imag(), 1e-14);
  EXPECT_TRUE(std::isinf(VortexState::fromParams(body, {}).diagnostics().min_gap));
}
